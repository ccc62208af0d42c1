// A small triangle's rows shaded together (WideRowsKernel, shade_wide.h): the pixels of all its
// covered rows in the band, one after another, a full vector at a time, where row by row a span of
// three or four pixels filled a quarter of a vector and paid a vector's fixed costs itself. The
// rows' ends are found a lane a row; each lane looks its row's values up in a table of the rows (a
// permutation, two for more rows than lanes), then takes the steps ShadeVectors takes for a
// pixel, in its order and rounding: the depth plane and test, t_v, eq. 4 or t_v itself and the
// lerps (or the planes' varyings); the pixels that pass are staged as ShadeVectors stages a vector
// it does not light where it stands (StagePassing), so they are lit alike and their colours land
// in the same order. A triangle shown hidden first (HiddenRows) is left at once. In a built-in
// scene of such triangles ('shells': 98,400 triangles, spans of 3.6 pixels) the rows' work, the
// ends and the per-span kernel entry had been 46 % of the frame (perf).
// A textual part of shade_wide.cpp, included inside its Highway target namespace once for each
// target, so it has no include guard and includes nothing itself.
// NOLINT(build/header_guard)

// Each row's values for the lanes' lookups: up to two vectors of rows (RowTables::kRows).
struct RowTables {
  static constexpr int kRows = 2 * kMaxLanes;
  enum Field { kOffset0, kInvLength, kOowA, kOowB, kNormal, kDn = kNormal + 3, kPosition = kDn + 3, kDp = kPosition + 3,
               kX0 = kDp + 3, kY, kIndex, kFields };
  HWY_ALIGN float field[kFields][kRows];
  // Pixel j of the rows' pixels in turn: its row and its place in the row's span, then (past the
  // last pixel, a vector's room) the last pixel again, so that a vector's lanes past the end are
  // a pixel of its own, with the same values. rows_together takes at most 2 lanes rows of at most
  // lanes / 2 pixels on average: lanes^2 pixels.
  HWY_ALIGN std::int32_t row_of[kMaxLanes * kMaxLanes + 2 * kMaxLanes];
  HWY_ALIGN std::int32_t in_row[kMaxLanes * kMaxLanes + 2 * kMaxLanes];
  int pixels = 0;
};

// The ends of rows [r, r + lanes) (span_ends_wide's, raster.cpp, a lane a row: the same steps in
// its order and rounding), and from them each row's fields, as span_params and ShadeVectors'
// locals give them (yc = y + 0.5, add_span_ends'), each given to store(field, value) (RowTables'
// fields). The lanes past the last row repeat it. With them, crossed(lower, swapped, sw_long,
// sw_short) is told where each lane's row crosses the edges (a material draw's inputs' ends).
template <class Store, class Crossed>
HWY_INLINE void RowEndsVector(const EdgeWalk& w, EdgeMode mode, const std::int32_t* y_of, const std::int32_t* x0_of,
                              int r, const Store& store, const Crossed& crossed) {
  const D d;
  const DI di;
  const WindowVertex &bottom = *w.bottom, &middle = *w.middle, &top = *w.top;
  const auto yi = hn::Load(di, y_of + r), x0 = hn::Load(di, x0_of + r);
  const V yc = hn::Add(hn::ConvertTo(d, yi), hn::Set(d, 0.5f)), one = hn::Set(d, 1.0f);
  // The short edge: bottom -> middle below the middle vertex, middle -> top above it.
  M lower = hn::Lt(yc, hn::Set(d, middle.y));  // (yc < middle.y && middle.y > bottom.y) || !(top.y > middle.y)
  if (!(middle.y > bottom.y)) lower = hn::FirstN(d, 0);
  if (!(top.y > middle.y)) lower = hn::FirstN(d, hn::Lanes(d));
  auto field_of = [&](const WindowVertex& v, int k) { return hn::Set(d, (&v.x)[k]); };  // WindowVertex's k-th float
  auto short_p = [&](int k) { return hn::IfThenElse(lower, field_of(bottom, k), field_of(middle, k)); };
  auto short_q = [&](int k) { return hn::IfThenElse(lower, field_of(middle, k), field_of(top, k)); };
  constexpr int kX = 0, kYf = 1, kOow = 3, kN = 4, kP = 7;
  const V s_long = hn::Div(hn::Sub(yc, field_of(bottom, kYf)), hn::Sub(field_of(top, kYf), field_of(bottom, kYf)));
  const V s_short = hn::Div(hn::Sub(yc, short_p(kYf)), hn::Sub(short_q(kYf), short_p(kYf)));
  V sw_long = s_long, sw_short = s_short;
  if (mode == EdgeMode::Exact) {  // edge_tw: b / ((1 - s) oow_p + b), b = s oow_q
    const V q_long = hn::Mul(s_long, field_of(top, kOow)), q_short = hn::Mul(s_short, short_q(kOow));
    sw_long = hn::Div(q_long, hn::Add(hn::Mul(hn::Sub(one, s_long), field_of(bottom, kOow)), q_long));
    sw_short = hn::Div(q_short, hn::Add(hn::Mul(hn::Sub(one, s_short), short_p(kOow)), q_short));
  }
  auto on_long = [&](int k, V f) { return hn::Add(field_of(bottom, k), hn::Mul(f, hn::Sub(field_of(top, k), field_of(bottom, k)))); };
  auto on_short = [&](int k, V f) { return hn::Add(short_p(k), hn::Mul(f, hn::Sub(short_q(k), short_p(k)))); };
  const V x_long = on_long(kX, s_long), x_short = on_short(kX, s_short);
  const M swapped = hn::Lt(x_short, x_long);  // a, the left end, is the short edge's
  auto a_of = [&](V on_l, V on_s) { return hn::IfThenElse(swapped, on_s, on_l); };
  auto b_of = [&](V on_l, V on_s) { return hn::IfThenElse(swapped, on_l, on_s); };
  const V ax = a_of(x_long, x_short), bx = b_of(x_long, x_short);
  const V length = hn::Sub(bx, ax);
  store(RowTables::kOffset0, hn::Sub(hn::Add(hn::ConvertTo(d, x0), hn::Set(d, 0.5f)), ax));
  store(RowTables::kInvLength, hn::IfThenElseZero(hn::Gt(length, hn::Zero(d)), hn::Div(one, length)));
  const V oow_l = on_long(kOow, s_long), oow_s = on_short(kOow, s_short);
  store(RowTables::kOowA, a_of(oow_l, oow_s));
  store(RowTables::kOowB, b_of(oow_l, oow_s));
  for (int k = 0; k < 3; ++k) {
    const V n_l = on_long(kN + k, sw_long), n_s = on_short(kN + k, sw_short);
    const V p_l = on_long(kP + k, sw_long), p_s = on_short(kP + k, sw_short);
    const V na = a_of(n_l, n_s), pa = a_of(p_l, p_s);
    store(RowTables::kNormal + k, na);
    store(RowTables::kDn + k, hn::Sub(b_of(n_l, n_s), na));
    store(RowTables::kPosition + k, pa);
    store(RowTables::kDp + k, hn::Sub(b_of(p_l, p_s), pa));
  }
  crossed(lower, swapped, sw_long, sw_short);
}

// Where rows [r, r + lanes) are: each one's first pixel's x and frame index, and its y.
HWY_INLINE void RowPlaceVector(const std::int32_t* y_of, const std::int32_t* x0_of, int width, int r, RowTables& tab) {
  const D d;
  const DI di;
  const auto yi = hn::Load(di, y_of + r), x0 = hn::Load(di, x0_of + r);
  hn::Store(hn::BitCast(d, x0), d, tab.field[RowTables::kX0] + r);
  hn::Store(hn::ConvertTo(d, yi), d, tab.field[RowTables::kY] + r);
  hn::Store(hn::BitCast(d, hn::Add(hn::Mul(yi, hn::Set(di, width)), x0)), d, tab.field[RowTables::kIndex] + r);
}

// The tables of rows [0, n): their places, with `ends` their ends' fields (RowEndsVector), and
// their pixels in turn.
// Rows [0, n): each one's y and first x (y_of, x0_of; up to a whole vector of rows, the last
// repeated), and their pixels in turn (row_of, in_row: each one's row and its index in the row's
// span; past the last, a vector's room of the last one again). Returns the pixels' count.
HWY_INLINE int ListRowPixels(const RowSpan<float>* rows, int n, std::int32_t* y_of, std::int32_t* x0_of,
                             std::int32_t* row_of, std::int32_t* in_row) {
  const DI di;
  const int lanes = int(hn::Lanes(di));
  const auto iota = hn::Iota(di, 0);
  int pixels = 0;  // a local: as tab.pixels it was read back after every store to the tables
  for (int r = 0; r < n; ++r) {
    const PixelRange& px = rows[r].px;
    y_of[r] = rows[r].y, x0_of[r] = px.x0;
    const auto row_index = hn::Set(di, r);
    for (int i = 0; i < px.x1 - px.x0; i += lanes) {  // Iota(di, i) with i a variable: GCC built it lane by lane on the stack
      hn::StoreU(row_index, di, row_of + pixels + i);
      hn::StoreU(hn::Add(iota, hn::Set(di, i)), di, in_row + pixels + i);
    }
    pixels += px.x1 - px.x0;
  }
  for (int r = n; r % lanes != 0; ++r) y_of[r] = y_of[n - 1], x0_of[r] = x0_of[n - 1];
  hn::StoreU(hn::Set(di, n - 1), di, row_of + pixels);
  hn::StoreU(hn::Set(di, rows[n - 1].px.x1 - rows[n - 1].px.x0 - 1), di, in_row + pixels);
  return pixels;
}

HWY_INLINE void FillRowTables(const EdgeWalk& w, EdgeMode mode, bool ends, const RowSpan<float>* rows, int n,
                              const Image& frame, RowTables& tab) {
  const int lanes = int(hn::Lanes(DI()));
  HWY_ALIGN std::int32_t y_of[RowTables::kRows], x0_of[RowTables::kRows];
  tab.pixels = ListRowPixels(rows, n, y_of, x0_of, tab.row_of, tab.in_row);
  for (int r = 0; r < n; r += lanes) {
    RowPlaceVector(y_of, x0_of, frame.width, r, tab);
    if (ends)
      RowEndsVector(w, mode, y_of, x0_of, r, [&](int field, V v) { hn::Store(v, D(), tab.field[field] + r); },
                    [](M, M, V, V) {});
  }
}

// Field `f` of each lane's row: one permutation of the first vector of rows, or with kTwo a
// second of the next and a blend.
template <bool kTwo>
HWY_INLINE V RowField(const RowTables& tab, int f, const hn::Vec<DI>& row) {
  return RowValue<kTwo>(tab.field[f], row);  // shade_inputs_wide-inl.h
}

// Pixels [j, j + lanes) of the rows: the depth test, the depth written, the passing pixels staged,
// their varyings from t_w along their rows or, as ShadeVectors' other cases, from the planes.
template <VaryingPlanes kVaryings, InlineTw kTw, bool kOrtho, bool kTwo>
HWY_INLINE void ShadeRowsVector(const SetupTriangle& t, const RowTables& tab, int j, Image& frame, Staging& st) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const auto row = hn::Load(di, tab.row_of + j), i = hn::Load(di, tab.in_row + j);
  auto field = [&](int f) { return RowField<kTwo>(tab, f, row); };
  const auto at = hn::Add(hn::BitCast(di, field(RowTables::kIndex)), i);
  const V x = hn::ConvertTo(d, hn::Add(hn::BitCast(di, field(RowTables::kX0)), i)), y = field(RowTables::kY);
  // TestDepth's, each lane at its own place; lanes past the last pixel repeat it, and so write its
  // depth as it does.
  const V z = StdClamp(PlaneAt(t.z, x, y), hn::Zero(d), hn::Set(d, 1.0f));
  const V below = hn::GatherIndex(d, frame.depth.data(), at);
  const M closer = hn::Lt(z, below);
  const M pass = hn::And(hn::FirstN(d, std::size_t(std::min(lanes, tab.pixels - j))), closer);
  hn::ScatterIndex(hn::IfThenElse(closer, z, below), d, frame.depth.data(), at);
  if (hn::AllFalse(d, pass)) return;
  V vary[6];
  if constexpr (kVaryings == VaryingPlanes::None) {  // SpanTw's and ShadeVectors' lerps, each lane its row's
    const V tv = LaneTv(field(RowTables::kOffset0), field(RowTables::kInvLength), i);
    V w = tv;
    if constexpr (kTw == InlineTw::Exact) w = ExactTw(tv, field(RowTables::kOowA), field(RowTables::kOowB));
    for (int k = 0; k < 3; ++k) {
      vary[k] = hn::Add(field(RowTables::kNormal + k), hn::Mul(w, field(RowTables::kDn + k)));
      vary[3 + k] = hn::Add(field(RowTables::kPosition + k), hn::Mul(w, field(RowTables::kDp + k)));
    }
  } else if constexpr (kVaryings == VaryingPlanes::Perspective) {
    const V w = hn::Div(hn::Set(d, 1.0f), PlaneAt(t.oow, x, y));
    for (int k = 0; k < 6; ++k) vary[k] = hn::Mul(PlaneAt(t.varying[k], x, y), w);
  } else {
    for (int k = 0; k < 6; ++k) vary[k] = PlaneAt(t.varying[k], x, y);
  }
  StagePassing<kOrtho>(st, frame, vary, at, pass);  // as ShadeVectors stages a vector it does not light where it stands
}

// Whether every covered pixel of the rows fails the depth test (shade_pixels: z < depth), shown
// without finding a pixel's depth: the largest depth the frame holds under them against a lower
// bound of the triangle's there, the depth plane's least value at the ends of its rows (the plane
// is linear along a row; in double, less the float evaluation's error: two fused roundings, each
// within half an ulp of |a0| + |dadx x| + |dady y|, taken four times over), clamped as z is.
// Such a triangle writes nothing, so it is left at once.
HWY_INLINE bool HiddenRows(const SetupTriangle& t, const RowSpan<float>* rows, int n, const Image& frame) {
  const D d;
  const int lanes = int(hn::Lanes(d));
  V deepest = hn::Zero(d);
  const double a0 = t.z.a0, dx = t.z.dadx, dy = t.z.dady;
  double least = std::numeric_limits<double>::infinity(), size = 0.0;
  for (int r = 0; r < n; ++r) {
    const PixelRange& px = rows[r].px;
    const float* depth = frame.depth.data() + frame.index(px.x0, rows[r].y);
    for (int i = 0; i < px.x1 - px.x0; i += lanes)
      deepest = hn::Max(deepest, hn::MaskedLoad(hn::FirstN(d, std::size_t(px.x1 - px.x0 - i)), d, depth + i));
    const double row = a0 + dy * rows[r].y, left = dx * px.x0, right = dx * (px.x1 - 1);
    least = std::min(least, row + std::min(left, right));
    size = std::max(size, std::abs(a0) + std::abs(dy * rows[r].y) + std::max(std::abs(left), std::abs(right)));
  }
  const double z_least = std::clamp(least - 0x1p-21 * size, 0.0, 1.0);
  return z_least >= double(hn::GetLane(hn::MaxOfLanes(d, deepest)));  // false for a NaN
}

// kAdaptive: adaptive:TOL's, whose queue of another triangle's long spans is shaded first, as
// ShadeSpanAdaptive shades it before a short span.
template <VaryingPlanes kVaryings, InlineTw kTw, bool kOrtho, bool kAdaptive>
void ShadeRowsWide(const ShadeContext& ctx, const SetupTriangle& t, const EdgeWalk& walk, EdgeMode mode,
                   const RowSpan<float>* rows, int n, Image& frame) {
  const int lanes = int(hn::Lanes(D()));
  if (HiddenRows(t, rows, n, frame)) return;
  Staging& st = *ctx.staging;
  if constexpr (kAdaptive)
    if (st.adaptive.shade_queue && st.adaptive.queued_triangle != &t) st.adaptive.shade_queue(st, frame);
  if (st.triangle != &t) {  // ShadeSpanWide's and ShadeVectors' bookkeeping, once for the triangle
    if ((st.count > 0 || st.holding > 0) && !LitAlike(st.ctx, ctx)) ShadeFlushWide(st, frame);
    st.ctx = ctx;
    st.triangle = &t;
    st.from_triangle = 0;
  }
  RowTables tab;  // a few KB of stack, not initialised: FillRowTables writes what is read
  FillRowTables(walk, mode, kVaryings == VaryingPlanes::None, rows, n, frame, tab);
  for (int j = 0; j < tab.pixels; j += lanes) {
    if (n <= lanes) ShadeRowsVector<kVaryings, kTw, kOrtho, false>(t, tab, j, frame, st);
    else ShadeRowsVector<kVaryings, kTw, kOrtho, true>(t, tab, j, frame, st);
  }
}

// WideMaterialRowEnds (shade_wide.h): RowEndsVector's ends and span_ends_with_inputs' inputs
// (ip + sw (iq - ip) on each edge, in.at's values of its vertices), a lane a row, into `rows`:
// the values stage_deferred takes for each of these rows (span_params', MaterialSpanEnds'), with
// the rows' places and pixels. tests/test_wide.cpp holds the pixels to the scalar code's.
void MaterialRowEnds(const EdgeWalk& w, EdgeMode mode, const SetupTriangle& t, const TriangleInputsT<float>& in,
                     const int* used, int used_count, const RowSpan<float>* spans, int n, const Image& frame,
                     MaterialRows& rows) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  HWY_ALIGN std::int32_t y_of[MaterialRows::kRows], x0_of[MaterialRows::kRows];
  const int pixels = ListRowPixels(spans, n, y_of, x0_of, rows.row_of, rows.in_row);
  const InputVaryingsT<float> &bottom = in.at[w.bottom - t.v], &middle = in.at[w.middle - t.v], &top = in.at[w.top - t.v];
  for (int r = 0; r < n; r += lanes) {
    const auto yi = hn::Load(di, y_of + r), x0 = hn::Load(di, x0_of + r);
    hn::Store(hn::ConvertTo(d, yi), d, rows.y + r);
    hn::Store(x0, di, rows.x0 + r);
    hn::Store(hn::Add(hn::Mul(yi, hn::Set(di, frame.width)), x0), di, rows.index + r);
    auto store = [&](int field, V v) {
      float* to = nullptr;
      switch (field) {
        case RowTables::kOffset0: to = rows.offset0; break;
        case RowTables::kInvLength: to = rows.inv_length; break;
        case RowTables::kOowA: to = rows.oow_a; break;
        case RowTables::kOowB: to = rows.oow_b; break;
        default:
          if (field < RowTables::kDn) to = rows.start[MaterialReads::kNormal + field - RowTables::kNormal];
          else if (field < RowTables::kPosition) to = rows.change[MaterialReads::kNormal + field - RowTables::kDn];
          else if (field < RowTables::kDp) to = rows.start[MaterialReads::kPosition + field - RowTables::kPosition];
          else to = rows.change[MaterialReads::kPosition + field - RowTables::kDp];
      }
      hn::Store(v, d, to + r);
    };
    auto crossed = [&](M lower, M swapped, V sw_long, V sw_short) {
      for (const int k : std::span(used, std::size_t(used_count))) {
        const V b = hn::Set(d, bottom.v[k]), m = hn::Set(d, middle.v[k]), tp = hn::Set(d, top.v[k]);
        const V on_long = hn::Add(b, hn::Mul(sw_long, hn::Sub(tp, b)));
        const V p = hn::IfThenElse(lower, b, m), q = hn::IfThenElse(lower, m, tp);
        const V on_short = hn::Add(p, hn::Mul(sw_short, hn::Sub(q, p)));
        const V a_end = hn::IfThenElse(swapped, on_short, on_long), b_end = hn::IfThenElse(swapped, on_long, on_short);
        hn::Store(a_end, d, rows.start[MaterialReads::kInputs + k] + r);
        hn::Store(hn::Sub(b_end, a_end), d, rows.change[MaterialReads::kInputs + k] + r);
      }
    };
    RowEndsVector(w, mode, y_of, x0_of, r, store, crossed);
  }
  rows.rows = n, rows.pixels = pixels;
}

// The target's floats a vector (rows_together's lanes).
int FloatLanes() { return int(hn::Lanes(D())); }

// The rows kernel for a kind of draw (WideRowsKernel: t_w inline or the planes, nothing
// recorded), else null.
template <VaryingPlanes kVaryings, InlineTw kTw, bool kAdaptive>
WideRowsKernel RowsKernelFor(const WideDraw& draw) {
  return draw.orthographic ? &ShadeRowsWide<kVaryings, kTw, true, kAdaptive> : &ShadeRowsWide<kVaryings, kTw, false, kAdaptive>;
}

WideRowsKernel SelectRowsKernel(const WideDraw& draw) {
  if (draw.records || draw.lit_vertices) return nullptr;
  if (draw.adaptive_shading || draw.rate > 1) {  // their short spans: ShadeSpanWide with t_w exact inline
    if (draw.varyings != VaryingPlanes::None || draw.inline_tw != InlineTw::Exact) return nullptr;
    return draw.adaptive_shading ? RowsKernelFor<VaryingPlanes::None, InlineTw::Exact, true>(draw)
                                 : RowsKernelFor<VaryingPlanes::None, InlineTw::Exact, false>(draw);
  }
  switch (draw.varyings) {  // plane, plane-noperspective
    case VaryingPlanes::Perspective: return RowsKernelFor<VaryingPlanes::Perspective, InlineTw::None, false>(draw);
    case VaryingPlanes::Linear: return RowsKernelFor<VaryingPlanes::Linear, InlineTw::None, false>(draw);
    case VaryingPlanes::None: break;
  }
  switch (draw.inline_tw) {
    case InlineTw::Exact: return RowsKernelFor<VaryingPlanes::None, InlineTw::Exact, false>(draw);
    case InlineTw::Linear: return RowsKernelFor<VaryingPlanes::None, InlineTw::Linear, false>(draw);
    default: return nullptr;
  }
}
