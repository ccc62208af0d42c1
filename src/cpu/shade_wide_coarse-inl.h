// rate:N's wide kernel: its shading points lit together (LightPoints), their varyings from t_w, and
// a long span's pixels interpolated between them (ShadeCoarse, CoarsePixels); shade.cpp's
// shade_coarse is the specification, every step its step. adaptive:TOL's kernel uses them too.
// A textual part of shade_wide.cpp, which includes it inside its Highway target namespace once
// for each target (foreach_target), so it has no include guard and includes nothing itself:
// shade_wide.cpp stays the one file that includes Highway, and this part uses its helpers
// (Light, ForVectors, TestDepth, WriteDepthAndRecords, WriteColour, LaneTv, ExactTw, ShadeFlushWide).
// NOLINT(build/header_guard)

// rate:N's shading points (shade.cpp, shade_coarse) lit kLitTogether vectors at a time from their
// varyings in `c` into its colours: templated on the projection alone, not on the span's kind of
// t_w or records, so that the lighting is compiled once for each (it is most of this file's
// compile time).
// With `terms`, each light's N.L and max(R.V, 0) are kept in c.ndl and c.rdv.
template <bool kOrtho>
HWY_NOINLINE void LightPoints(const ShadeContext& ctx, CoarsePoints& c, int points, bool terms = false) {
  const D d;
  const int lanes = int(hn::Lanes(d));
  for (int j0 = 0; j0 < points; j0 += kLitTogether * lanes) {
    ForVectors(std::min(kLitTogether, (points - j0 + lanes - 1) / lanes), [&](auto kv) {
      constexpr int K = decltype(kv)::value;
      V3 nrm[K], pos[K], colour[K];
      for (int k = 0; k < K; ++k) {
        const std::size_t o = std::size_t(j0 + k * lanes);
        nrm[k] = {hn::LoadU(d, &c.varying[0][o]), hn::LoadU(d, &c.varying[1][o]), hn::LoadU(d, &c.varying[2][o])};
        pos[k] = {hn::LoadU(d, &c.varying[3][o]), hn::LoadU(d, &c.varying[4][o]), hn::LoadU(d, &c.varying[5][o])};
      }
      float* ndl[kMaxLights];
      float* rdv[kMaxLights];
      float* distance[kMaxLights];
      for (int j = 0; j < kMaxLights; ++j) {
        ndl[j] = c.ndl[j].data();
        rdv[j] = c.rdv[j].data();
        distance[j] = c.light_distance[j].data();
      }
      const LightTerms kept{ndl, rdv, distance, c.position_length.data(), c.normal_length.data(), std::size_t(j0)};
      Light<kOrtho, K>(ctx, nrm, pos, colour, terms ? &kept : nullptr);
      for (int k = 0; k < K; ++k) {
        const std::size_t o = std::size_t(j0 + k * lanes);
        hn::StoreU(colour[k].x, d, &c.colour[0][o]);
        hn::StoreU(colour[k].y, d, &c.colour[1][o]);
        hn::StoreU(colour[k].z, d, &c.colour[2][o]);
      }
    });
  }
}

// t_w of each lane's pixel: eq. 4 at its t_v (LaneTv, ExactTw), or the span's array's, read at
// most at pixel count - 1 (lanes past the span read that pixel).
template <InlineTw kTw>
HWY_INLINE V PixelTw(const SpanPixels<float>& span, const SpanEnd& a, const SpanEnd& b, const float* tw,
                     hn::Vec<DI> pixel) {
  if constexpr (kTw == InlineTw::None) return hn::GatherIndex(D(), tw, hn::Min(pixel, hn::Set(DI(), span.count - 1)));
  return ExactTw(LaneTv(span.offset0, span.inv_length, pixel), a.oow, b.oow);
}

// The t_w of a span's `points` shading points (coarse_point: every `rate`-th pixel and the last)
// into c.tw, a vector at a time, tw_at(pixels) giving the t_w at each lane's pixel.
template <class TwAt>
HWY_INLINE void PointTws(int points, int count, int rate, CoarsePoints& c, const TwAt& tw_at) {
  const DI di;
  const auto last_pixel = hn::Set(di, count - 1);
  for (int j = 0; j < points; j += int(hn::Lanes(di))) {
    const auto pixel = hn::Min(hn::Mul(hn::Add(hn::Iota(di, 0), hn::Set(di, j)), hn::Set(di, rate)), last_pixel);
    hn::StoreU(tw_at(pixel), D(), &c.tw[std::size_t(j)]);
  }
}

// Each segment's 1 / (t_w,k+1 - t_w,k), 0 where the two are equal (shade.cpp's shade_coarse and
// shade_adaptive, light_points), for the points k in [from, to - 1) of `c`, a vector at a time:
// the lanes from the last point on are written too, from whatever the arrays' room holds.
HWY_INLINE void SegmentInverses(CoarsePoints& c, int from, int to) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  for (int j = from; j + 1 < to; j += int(hn::Lanes(d))) {
    const V dtw = hn::Sub(hn::LoadU(d, &c.tw[std::size_t(j) + 1]), hn::LoadU(d, &c.tw[std::size_t(j)]));
    hn::StoreU(hn::IfThenElseZero(hn::Ne(dtw, zero), hn::Div(one, dtw)), d, &c.inv[std::size_t(j)]);
  }
}

// The varyings of points [0, n) of `c` at their t_w (c.tw), a vector at a time, as ShadeVectors
// takes them from t_w.
// With `base`: points [base, base + n) (a vector's lanes past them are written too, so spans' points
// are set in the order they lie in `c`).
HWY_INLINE void PointVaryings(const SpanEnd& a, const SpanEnd& b, CoarsePoints& c, int n, int base = 0) {
  const D d;
  const glm::vec3 dn = b.normal - a.normal, dp = b.position - a.position;
  const float from[6] = {a.normal.x, a.normal.y, a.normal.z, a.position.x, a.position.y, a.position.z};
  const float delta[6] = {dn.x, dn.y, dn.z, dp.x, dp.y, dp.z};
  for (int j = base; j < base + n; j += int(hn::Lanes(d))) {
    const V w = hn::LoadU(d, &c.tw[std::size_t(j)]);
    for (int k = 0; k < 6; ++k)
      hn::StoreU(hn::Add(hn::Set(d, from[k]), hn::Mul(w, hn::Set(d, delta[k]))), d, &c.varying[k][std::size_t(j)]);
  }
}

template <InlineTw kTw, bool kRecords>
HWY_INLINE void CoarsePixels(const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b, const SpanPixels<float>& span,
                             const float* tw, int x0, int y, float bound_lsb, Image& frame, CoarsePoints& c, int rate,
                             const std::int32_t* lit_apart = nullptr, int base = 0);

// The lanes of p that pass, less those lit apart (lit_apart[i] != 0: adaptive's windows lit at
// every pixel, ShadingPlan::lit_from).
HWY_INLINE M PassingHere(const PixelVector& p, const std::int32_t* lit_apart, int i) {
  if (!lit_apart) return p.pass;
  const DI di;
  return hn::AndNot(hn::RebindMask(D(), hn::Ne(hn::LoadU(di, lit_apart + i), hn::Zero(di))), p.pass);
}

// The light sums alone (Phong's kSums) take no material but the exponent.
struct ShininessOnly {
  float s;
  HWY_INLINE V shininess(int) const { return hn::Set(D(), s); }
};

// WideCoarseLightSums (shade_wide.h): light_points' steps, each the scalar step: the points' t_w
// read from the span's (coarse_point), their varyings as PointVaryings takes them, normalized
// and faced as Light does, and light_sums_as (Phong's kSums) kLitTogether vectors at a time.
template <bool kOrtho>
void CoarseLightSumsAs(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, float shininess, const float* tw,
                       int count, CoarsePoints& c, float* point_tw, float* inv, glm::vec3* diffuse, glm::vec3* specular) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d)), rate = ctx.rate, points = coarse_points(count, rate);
  c.resize(std::size_t(points + 2 * lanes));
  PointTws(points, count, rate, c, [&](hn::Vec<DI> pixel) { return hn::GatherIndex(d, tw, pixel); });
  PointVaryings(a, b, c, points);
  for (int j0 = 0; j0 < points; j0 += kLitTogether * lanes) {
    ForVectors(std::min(kLitTogether, (points - j0 + lanes - 1) / lanes), [&](auto kv) {
      constexpr int K = decltype(kv)::value;
      V3 nrm[K], pos[K], sums_d[K], sums_s[K];
      for (int k = 0; k < K; ++k) {
        const std::size_t o = std::size_t(j0 + k * lanes);
        nrm[k] = {hn::LoadU(d, &c.varying[0][o]), hn::LoadU(d, &c.varying[1][o]), hn::LoadU(d, &c.varying[2][o])};
        pos[k] = {hn::LoadU(d, &c.varying[3][o]), hn::LoadU(d, &c.varying[4][o]), hn::LoadU(d, &c.varying[5][o])};
      }
      FacedUnitNormals(nrm, ctx.flip_normal, nullptr);  // as Light takes them
      Phong<kOrtho, K, ShininessOnly, true>(ShininessOnly{shininess}, *ctx.lights, nrm, pos, sums_d, nullptr, &sums_s);
      for (int k = 0; k < K; ++k) {
        const std::size_t o = std::size_t(j0 + k * lanes);
        const V parts[6] = {sums_d[k].x, sums_d[k].y, sums_d[k].z, sums_s[k].x, sums_s[k].y, sums_s[k].z};
        for (int q = 0; q < 6; ++q) hn::StoreU(parts[q], d, &c.sums[q][o]);
      }
    });
  }
  SegmentInverses(c, 0, points);
  c.inv[std::size_t(points - 1)] = 0.0f;
  if (!point_tw) return;  // the deferred batches read the points where they lie (CoarseSums)
  for (int j = 0; j < points; ++j) {
    point_tw[j] = c.tw[std::size_t(j)], inv[j] = c.inv[std::size_t(j)];
    diffuse[j] = glm::vec3(c.sums[0][std::size_t(j)], c.sums[1][std::size_t(j)], c.sums[2][std::size_t(j)]);
    specular[j] = glm::vec3(c.sums[3][std::size_t(j)], c.sums[4][std::size_t(j)], c.sums[5][std::size_t(j)]);
  }
}

void CoarseLightSums(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, float shininess, const float* tw,
                     int count, CoarsePoints& c, float* point_tw, float* inv, glm::vec3* diffuse, glm::vec3* specular) {
  if (ctx.orthographic) CoarseLightSumsAs<true>(ctx, a, b, shininess, tw, count, c, point_tw, inv, diffuse, specular);
  else CoarseLightSumsAs<false>(ctx, a, b, shininess, tw, count, c, point_tw, inv, diffuse, specular);
}

// rate:N's span of at least kCoarseFrom pixels (ShadeContext::rate; shade.cpp's shade_coarse is
// the specification): the shading points' t_w and varyings, their lighting (LightPoints), and
// each vector of pixels' two segment colours taken by permutations of vectors loaded at its first
// segment, interpolated in t_w; every step the scalar step. Written at once, not staged.
template <InlineTw kTw, bool kRecords>
HWY_NOINLINE void ShadeCoarse(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                              const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb,
                              Image& frame, CoarsePoints& c) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d)), rate = ctx.rate, last = span.count - 1;
  {  // a span that shows no pixel past the depth test writes nothing: its points are not lit
    const std::size_t row = frame.index(0, y);
    const V yv = hn::Set(d, float(y));
    bool shows = false;
    for (int i = 0; i < span.count && !shows; i += lanes) shows = !hn::AllFalse(d, TestDepth(t, frame, row, x0, i, span.count, yv).pass);
    if (!shows) return;
  }
  const int points = coarse_points(span.count, rate);
  c.resize(std::size_t(points + 2 * lanes));
  PointTws(points, span.count, rate, c, [&](hn::Vec<DI> pixel) { return PixelTw<kTw>(span, a, b, tw, pixel); });
  PointVaryings(a, b, c, points);
  if (ctx.orthographic) LightPoints<true>(ctx, c, points);
  else LightPoints<false>(ctx, c, points);
  if (kRecords && !frame.error_bound_lsb.empty())  // the shading's bound, as the scalar code records it
    bound_lsb = std::min(255.0f, bound_lsb + coarse_shading_bound(ctx, a, b, c.tw.data(), points));
  CoarsePixels<kTw, kRecords>(t, a, b, span, tw, x0, y, bound_lsb, frame, c, rate);
}

// rate:N's pixels, and adaptive:TOL's where no window is split: the points of `c` (from `base`) lit
// at every `rate`-th pixel and the last, and each vector of pixels' two segment colours taken by
// permutations of vectors loaded at its first segment, interpolated in t_w; pixels lit apart are
// left to their lighting.
template <InlineTw kTw, bool kRecords>
HWY_INLINE void CoarsePixels(const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b, const SpanPixels<float>& span,
                             const float* tw, int x0, int y, float bound_lsb, Image& frame, CoarsePoints& c, int rate,
                             const std::int32_t* lit_apart, int base) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d)), last = span.count - 1;
  const int points = coarse_points(span.count, rate);
  const auto last_pixel = hn::Set(di, last);
  SegmentInverses(c, base, base + points);
  // A vector of pixels from i (a multiple of the lanes, and so of N) spans the segments from i / N:
  // lane l's are segment i / N + l / N and the next (gathers instead cost 1.8x exact's frame on
  // 'spheres', AVX-512, this Zen 5).
  const int shift = __builtin_ctz(unsigned(rate));  // N a power of two: rate:2, 4, 8, adaptive's kTop
  const auto segment = hn::ShiftRightSame(hn::Iota(di, 0), shift);
  const auto this_point = hn::IndicesFromVec(d, segment);
  const auto next_point = hn::IndicesFromVec(d, hn::Add(segment, hn::Set(di, 1)));
  const std::size_t final_point = std::size_t(base + points - 1);
  const std::size_t row = frame.index(0, y);
  const V yv = hn::Set(d, float(y));
  for (int i = 0; i < span.count; i += lanes) {
    PixelVector px = TestDepth(t, frame, row, x0, i, span.count, yv);
    px.pass = PassingHere(px, lit_apart, i);
    if (hn::AllFalse(d, px.pass)) continue;
    const auto pixel = hn::Add(hn::Iota(di, 0), hn::Set(di, i));
    const std::size_t first = std::size_t(base + i / rate);
    const V tw0 = hn::TableLookupLanes(hn::LoadU(d, &c.tw[first]), this_point);
    // The pixels' t_w: the array's a vector at a time where the model wrote it, else eq. 4 inline.
    const V w = kTw == InlineTw::None ? hn::MaskedLoad(px.inside, d, tw + i) : PixelTw<kTw>(span, a, b, tw, pixel);
    const V along = hn::Mul(hn::Sub(w, tw0), hn::TableLookupLanes(hn::LoadU(d, &c.inv[first]), this_point));
    const M point = hn::RebindMask(d, hn::Eq(hn::And(pixel, hn::Set(di, rate - 1)), hn::Zero(di)));
    const M final_pixel = hn::RebindMask(d, hn::Eq(pixel, last_pixel));
    auto channel = [&](int k) {
      const V here = hn::LoadU(d, &c.colour[k][first]);
      const V c0 = hn::TableLookupLanes(here, this_point), c1 = hn::TableLookupLanes(here, next_point);
      const V between = hn::Add(c0, hn::Mul(along, hn::Sub(c1, c0)));
      return hn::IfThenElse(point, c0, hn::IfThenElse(final_pixel, hn::Set(d, c.colour[k][final_point]), between));
    };
    WriteDepthAndRecords<kRecords>(t, px, bound_lsb, frame);
    WriteColour(V3{channel(0), channel(1), channel(2)}, px, frame);
  }
}


// Before a long span of rate:N or adaptive:TOL, whose pixels are written where they stand: staged
// pixels of earlier triangles are written first (this triangle's are other pixels than the span's,
// so they may wait: ShadeVectors' rule for a vector lit where it stands), and pixels the span
// stages after (adaptive's windows lit at every pixel) are lit under this triangle's lighting, as
// ShadeSpanWide sets it.
HWY_INLINE Staging& BeforeCoarseSpan(const ShadeContext& ctx, const SetupTriangle& t, Image& frame) {
  Staging& st = *ctx.staging;
  if (st.holding > 0 || st.count > (st.triangle == &t ? st.from_triangle : 0)) ShadeFlushWide(st, frame);
  if (st.triangle != &t) st.ctx = ctx;
  return st;
}
