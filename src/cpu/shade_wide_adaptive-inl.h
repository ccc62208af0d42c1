// adaptive:TOL's wide kernel: the chord bound of a vector of windows (WindowStrides), the queue of
// a triangle's long spans and its rounds (ShadeQueue), and a queued span's pixels (ShadeAdaptive).
// A textual part of shade_wide.cpp, which includes it inside its Highway target namespace once
// for each target (foreach_target), so it has no include guard and includes nothing itself:
// shade_wide.cpp stays the one file that includes Highway, and this part uses its helpers
// (TestDepth, LightPoints, PointVaryings, CoarsePixels, ShadeVectors, BeforeCoarseSpan).
// NOLINT(build/header_guard)

// decide_window (shading_plan.h) for the windows k = 0 .. windows - 1 between the points k and
// k + 1 of `c`, each `window` pixels long (or shorter, ending at its span's last pixel) as `lane`
// gives them, in pixels of `tw`, of spans' ends as `lane` gives them too, a vector of windows at a
// time: window_chord and chord_lsb (cpu/chord_bound.cpp) at the whole window, its
// longest half and its longest quarter in one pass over the lights (kept per light for a second
// pass, the terms spilled: 1.5 ms of corridor's frame), every step the scalar step, std::min and
// std::max with their comparisons, t_w at the halves and quarters from the span's array, and the
// lengths those the lighting took (LightTerms). Writes each window's stride and bound.
HWY_NOINLINE void WindowStrides(const ChordSpan& chord, const CoarsePoints& c, const float* tw, int windows,
                                const WindowLanes& lane, int window, float tolerance_lsb, std::int32_t* strides,
                                float* bounds) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f), shorter = hn::Set(d, kChordShorter);
  const V inf = hn::Set(d, std::numeric_limits<float>::infinity()), eighth = hn::Set(d, 0.125f);
  const V margin = hn::Set(d, kChordSignMargin), ks = hn::Set(d, chord.ks), tol = hn::Set(d, tolerance_lsb);
  auto std_min = [](V a, V b) { return hn::IfThenElse(hn::Lt(b, a), b, a); };
  auto std_max = [](V a, V b) { return hn::IfThenElse(hn::Lt(a, b), b, a); };
  // The lower bound of a length over the window from its ends' (eq. B3).
  auto least = [&](const std::vector<float>& length, std::size_t k, V change) {
    return hn::Mul(hn::Mul(hn::Sub(hn::Add(hn::LoadU(d, &length[k]), hn::LoadU(d, &length[k + 1])), change), half), shorter);
  };
  const int lights = chord.lights;
  for (int k = 0; k < windows; k += lanes) {
    const std::size_t k0 = std::size_t(k), k1 = k0 + 1;
    const V tw0 = hn::LoadU(d, &c.tw[k0]), tw1 = hn::LoadU(d, &c.tw[k1]);
    const V dw_signed = hn::Sub(tw1, tw0), dw = hn::Abs(dw_signed);
    // The shares of the longest half and quarter (decide_window's; unused where the whole passes).
    // Lanes past the span's windows read its last pixel: the array ends there.
    const auto p0 = hn::LoadU(di, lane.start + k), p1 = hn::LoadU(di, lane.stop + k), last = hn::LoadU(di, lane.last + k);
    const auto at = [&](int offset) { return hn::GatherIndex(d, tw, hn::Min(hn::Add(p0, hn::Set(di, offset)), last)); };
    const V t2 = at(window / 4), t4 = at(window / 2), t6 = at(3 * window / 4);
    // decide_window's `p0 + stride >= p1`: a short last window has no point at that stride.
    const M has_half = hn::RebindMask(d, hn::Lt(hn::Add(p0, hn::Set(di, window / 2)), p1));
    const M has_quarter = hn::RebindMask(d, hn::Lt(hn::Add(p0, hn::Set(di, window / 4)), p1));
    const V inv_dw = hn::Div(one, dw);
    auto share = [&](V at, V prev) {  // std::min(1.0f, std::abs(at - prev) * inv_dw)
      const V x = hn::Mul(hn::Abs(hn::Sub(at, prev)), inv_dw);
      return hn::IfThenElse(hn::Lt(x, one), x, one);
    };
    constexpr int kShares = 3;  // the whole window, its longest half, its longest quarter
    const V phi[kShares] = {
        one, std_max(std_max(zero, share(t4, tw0)), share(tw1, t4)),
        std_max(std_max(std_max(std_max(zero, share(t2, tw0)), share(t4, t2)), share(t6, t4)), share(tw1, t6))};
    V sums[kShares] = {zero, zero, zero};
    const V DN = hn::Mul(dw, hn::LoadU(d, lane.dn + k)), DP = hn::Mul(dw, hn::LoadU(d, lane.dp + k));
    const V n_w = least(c.normal_length, k0, DN);
    M bad = hn::Not(hn::Gt(n_w, zero));
    const V an = hn::Div(DN, n_w);
    V av = zero;
    if (!chord.orthographic) {
      const V p_w = least(c.position_length, k0, DP);
      bad = hn::Or(bad, hn::Not(hn::Gt(p_w, zero)));
      av = hn::Div(DP, p_w);
    }
    // Three passes over the lights, each lane's steps in window_chord's order: the rates and R.V's
    // bounds; the powers of every light side by side (one light's squarings are a chain of
    // dependent multiplies, a quarter of this function's time when taken a light at a time); the
    // terms and their sums.
    struct Rates {
      V A, A1, A2, e1, b1, y_hi, y_lo;
    };
    Rates rate[kMaxLights];
    V specular = zero, magnitude = hn::Set(d, chord.ka);
    for (int j = 0; j < lights; ++j) {
      const ChordLight& cl = chord.light[j];
      V al = zero, A = one, A1 = zero, A2 = zero;
      if (cl.type != 0) {
        const V d_w = least(c.light_distance[j], k0, DP);
        const V d2 = hn::Mul(d_w, d_w);
        bad = hn::Or(bad, hn::Not(hn::Ge(d2, hn::Set(d, 1e-8f))));
        const V inv = hn::Div(one, d_w);
        al = hn::Mul(DP, inv);
        A = hn::Mul(inv, inv);
        A1 = hn::Mul(hn::Mul(hn::Set(d, 2.0f), al), A);
        A2 = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 10.0f), al), al), A);
        if (cl.range_rate > 0.0f) A1 = hn::Add(A1, hn::Mul(hn::Mul(DP, hn::Set(d, cl.range_rate)), A));
        if (cl.cone_rate > 0.0f) A1 = hn::Add(A1, hn::Mul(hn::Mul(al, hn::Set(d, cl.cone_rate)), A));
      }
      const V e1 = hn::Add(an, al);
      const V b1 = hn::Add(hn::Add(hn::Mul(hn::Set(d, 4.0f), an), hn::Mul(hn::Set(d, 3.0f), al)), av);
      const V CA = hn::Mul(hn::Set(d, cl.colour), A);
      specular = hn::Add(specular, hn::Mul(CA, ks));
      magnitude = hn::Add(magnitude, hn::Mul(CA, hn::Set(d, chord.kd + chord.ks)));
      const V x0 = hn::LoadU(d, &c.ndl[j][k0]), x1 = hn::LoadU(d, &c.ndl[j][k1]);
      const M ends_lit = hn::And(hn::Gt(x0, zero), hn::Gt(x1, zero));
      const V r0 = hn::IfThenElseZero(ends_lit, hn::LoadU(d, &c.rdv[j][k0]));
      const V r1 = hn::IfThenElseZero(ends_lit, hn::LoadU(d, &c.rdv[j][k1]));
      const V curve_y = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 3.0f), b1), b1), eighth);
      const V y_hi = hn::IfThenElse(
          ends_lit, std_min(std_min(one, hn::Mul(hn::Add(hn::Add(r0, r1), b1), half)), hn::Add(std_max(r0, r1), curve_y)), one);
      const M lo_known = hn::And(ends_lit, hn::And(hn::Gt(r0, zero), hn::Gt(r1, zero)));
      const V y_lo = hn::IfThenElse(
          lo_known, std_max(hn::Mul(hn::Sub(hn::Add(r0, r1), b1), half), hn::Sub(std_min(r0, r1), curve_y)), hn::Set(d, -1.0f));
      rate[j] = {A, A1, A2, e1, b1, y_hi, y_lo};
    }
    V power[kMaxLights];  // y_hi^m (chord_power), each light's chain beside the others'
    if (chord.ks > 0.0f && chord.power >= 0) {
      V base[kMaxLights];
      for (int j = 0; j < lights; ++j) {
        power[j] = one;
        base[j] = rate[j].y_hi;
      }
      for (int m = chord.power; m > 0; m >>= 1)
        for (int j = 0; j < lights; ++j) {
          if (m & 1) power[j] = hn::Mul(power[j], base[j]);
          base[j] = hn::Mul(base[j], base[j]);
        }
    }
    V lowest[3];  // eq. B10: each channel's lower bound on the window
    for (int ch = 0; ch < 3; ++ch) lowest[ch] = hn::Set(d, chord.ka3[ch]);
    for (int j = 0; j < lights; ++j) {
      const ChordLight& cl = chord.light[j];
      const V A = rate[j].A, A1 = rate[j].A1, A2 = rate[j].A2, e1 = rate[j].e1, b1 = rate[j].b1;
      const V y_hi = rate[j].y_hi, y_lo = rate[j].y_lo;
      const V x0 = hn::LoadU(d, &c.ndl[j][k0]), x1 = hn::LoadU(d, &c.ndl[j][k1]);
      const V curve_x = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 3.0f), e1), e1), eighth);
      const V x_hi = std_min(hn::Mul(hn::Add(hn::Add(x0, x1), e1), half), hn::Add(std_max(x0, x1), curve_x));
      const V x_lo = std_max(hn::Mul(hn::Sub(hn::Add(x0, x1), e1), half), hn::Sub(std_min(x0, x1), curve_x));
      V A_lo = cl.type == 0 ? one : zero;  // window_chord's
      if (cl.type != 0 && cl.smooth) {
        const V far = hn::Mul(std_max(hn::LoadU(d, &c.light_distance[j][k0]), hn::LoadU(d, &c.light_distance[j][k1])),
                              hn::Set(d, kChordLonger));
        A_lo = hn::Div(one, std_max(hn::Mul(far, far), hn::Set(d, 1e-8f)));
      }
      const V diffuse_lo = std_max(x_lo, zero);
      for (int ch = 0; ch < 3; ++ch)
        lowest[ch] = hn::Add(lowest[ch], hn::Mul(hn::Mul(A_lo, hn::Set(d, cl.colour3[ch])),
                                                 hn::Mul(hn::Set(d, chord.kd3[ch]), diffuse_lo)));
      const M dark = hn::Lt(x_hi, hn::Neg(margin));
      V g0 = zero, g1 = zero, g2 = zero;  // window_chord's
      if (chord.ks > 0.0f) {
        const M has = hn::Gt(y_hi, zero);
        const V s = hn::Set(d, chord.shininess), s2 = hn::Set(d, chord.shininess * (chord.shininess - 1.0f));
        if (chord.power >= 0) {
          const V p = power[j];
          g2 = hn::Mul(s2, p);
          g1 = hn::Mul(s, hn::Mul(y_hi, p));
          g0 = hn::Mul(hn::Mul(y_hi, y_hi), p);
        } else {
          g0 = y_hi;
          g1 = s;
          g2 = hn::IfThenElse(hn::Gt(y_lo, zero), hn::Div(s2, y_lo), inf);
        }
        g0 = hn::IfThenElseZero(has, g0);
        g1 = hn::IfThenElseZero(has, g1);
        g2 = hn::IfThenElseZero(has, g2);
      }
      const V Cd = hn::Set(d, cl.colour * chord.kd), Cs = hn::Set(d, cl.colour * chord.ks);
      const V l1d = hn::Mul(Cd, hn::Add(A1, hn::Mul(A, e1)));
      const V l1s = hn::Mul(Cs, hn::Add(hn::Mul(A1, g0), hn::Mul(hn::Mul(A, b1), g1)));
      const M crossing = hn::Not(hn::Gt(x_lo, margin));
      const V jump = hn::IfThenElseZero(crossing, hn::Mul(hn::Mul(Cs, A), g0));
      const M twice = cl.smooth ? hn::Not(crossing) : hn::FirstN(d, 0);
      const V two_A1 = hn::Mul(hn::Set(d, 2.0f), A1), three_A = hn::Mul(hn::Set(d, 3.0f), A);
      const V m2d = hn::IfThenElse(
          twice, hn::Mul(Cd, hn::Add(hn::Add(A2, hn::Mul(two_A1, e1)), hn::Mul(three_A, hn::Mul(e1, e1)))), inf);
      const V b2 = hn::Mul(b1, b1);
      const V spec2 = hn::Add(hn::Add(hn::Mul(A2, g0), hn::Mul(hn::Add(hn::Mul(two_A1, b1), hn::Mul(three_A, b2)), g1)),
                              hn::Mul(hn::Mul(A, b2), g2));
      const V m2s = hn::IfThenElse(hn::And(twice, hn::Lt(g2, inf)), hn::Mul(Cs, spec2), inf);
      for (int i = 0; i < kShares; ++i) {  // chord_lsb's sum at phi[i]
        const V p = phi[i], pp = hn::Mul(phi[i], phi[i]);
        const V diffuse = std_min(hn::Mul(hn::Mul(pp, m2d), eighth), hn::Mul(hn::Mul(p, l1d), half));
        const V spec = std_min(hn::Mul(hn::Mul(pp, m2s), eighth), hn::Mul(hn::Mul(p, l1s), half));
        sums[i] = hn::Add(sums[i], hn::IfThenZeroElse(dark, hn::Add(hn::Add(diffuse, spec), jump)));
      }
    }
    const V slack = hn::IfThenZeroElse(
        bad, hn::Mul(hn::Set(d, 255.0f), hn::Add(hn::Mul(hn::Set(d, 1e-4f), specular), hn::Mul(hn::Set(d, 1e-5f), magnitude))));
    const V saturated_at = hn::Set(d, kChordSaturated);
    const M saturated = hn::And(hn::And(hn::Ge(lowest[0], saturated_at), hn::Ge(lowest[1], saturated_at)),
                                hn::Ge(lowest[2], saturated_at));
    V e[kShares];  // chord_lsb: infinity where no bound holds, the slack alone where saturated
    for (int i = 0; i < kShares; ++i)
      e[i] = hn::IfThenElse(bad, inf, hn::IfThenElse(saturated, slack, hn::Add(hn::Mul(hn::Set(d, 255.0f), sums[i]), slack)));
    // decide_window's order: whole, one t_w, halves, quarters, every pixel.
    const M whole_ok = hn::Le(e[0], tol), flat = hn::Eq(dw_signed, zero);
    const M open = hn::Not(hn::Or(whole_ok, flat));
    const M halves_ok = hn::And(hn::And(open, has_half), hn::Le(e[1], tol));
    const M quarters_ok = hn::AndNot(halves_ok, hn::And(hn::And(open, has_quarter), hn::Le(e[2], tol)));
    const M every = hn::AndNot(hn::Or(halves_ok, quarters_ok), open);
    auto stride = hn::Set(di, window);
    stride = hn::IfThenElse(hn::RebindMask(di, halves_ok), hn::Set(di, window / 2), stride);
    stride = hn::IfThenElse(hn::RebindMask(di, quarters_ok), hn::Set(di, window / 4), stride);
    stride = hn::IfThenZeroElse(hn::RebindMask(di, every), stride);
    const V bound = hn::IfThenElse(
        whole_ok, e[0],
        hn::IfThenElse(flat, slack, hn::IfThenElse(halves_ok, e[1], hn::IfThenElseZero(quarters_ok, e[2]))));
    hn::StoreU(stride, di, strides + k0);
    hn::StoreU(bound, d, bounds + k0);
  }
}

// Window k of the WindowStrides lanes: pixels p0 to p1 of a span whose pixel 0 is at `tw` in the t_w
// array the lanes read.
HWY_INLINE void SetLane(AdaptivePoints& ap, std::size_t k, int tw, int p0, int p1, int last, SpanChanges changes) {
  ap.lane_start[k] = tw + p0;
  ap.lane_stop[k] = tw + p1;
  ap.lane_last[k] = tw + last;
  ap.lane_dn[k] = changes.dn;
  ap.lane_dp[k] = changes.dp;
}

// Which of the span's pixels pass the depth test (SpanCoverage), a vector at a time as the pixel
// loops test them; false where none does.
HWY_INLINE bool Coverage(const SetupTriangle& t, const Image& frame, const QueuedSpan& q, SpanCoverage& out) {
  const D d;
  const int lanes = int(hn::Lanes(d)), count = q.span.count;
  const std::size_t row = frame.index(0, q.y);
  const V yv = hn::Set(d, float(q.y));
  out.bits.resize(std::size_t(count + 63) / 64);
  std::uint64_t shows = 0, word = 0;
  for (int i = 0; i < count; i += lanes) {  // 64 is a multiple of the lanes
    word |= MaskBits(TestDepth(t, frame, row, q.x0, i, count, yv).pass) << (i & 63);
    if (((i + lanes) & 63) == 0 || i + lanes >= count) {
      out.bits[std::size_t(i) >> 6] = word;
      shows |= word;
      word = 0;
    }
  }
  return shows != 0;
}

template <bool kRecords, bool kOrtho>
void ShadeAdaptive(const SetupTriangle& t, std::size_t i, Staging& st, Image& frame);

// WindowStrides over the queue's `pairs` windows as its lanes give them; the lanes past the last
// read its window again.
HWY_INLINE void DecideQueued(AdaptivePoints& ap, const CoarsePoints& points, int pairs, int window, float tolerance,
                             const ChordSpan& chord) {
  const int lanes = int(hn::Lanes(D()));
  for (int k = pairs; k < pairs + lanes; ++k) SetLane(ap, std::size_t(k), ap.lane_start[std::size_t(pairs - 1)], 0, 0, 0, {chord.dn, chord.dp});
  ap.strides.resize(std::size_t(pairs + lanes));
  ap.bounds.resize(std::size_t(pairs + lanes));
  const WindowLanes lane{ap.lane_start.data(), ap.lane_stop.data(), ap.lane_last.data(), ap.lane_dn.data(), ap.lane_dp.data()};
  WindowStrides(chord, points, ap.queued_tw.data(), pairs, lane, window, tolerance, ap.strides.data(), ap.bounds.data());
}

// Window `at`'s plan from its decision, or whole with bound 0 where it shows no pixel (shading_plan.h).
HWY_INLINE WindowPlan QueuedPlan(const AdaptivePoints& ap, const SpanCoverage& coverage, int at, int p0, int p1, int window) {
  return coverage.shows(p0, p1) ? WindowPlan{ap.strides[std::size_t(at)], ap.bounds[std::size_t(at)]} : WindowPlan{window, 0.0f};
}

// ShadeQueue's first round: the `total` top points of the spans that show a pixel, lit with their
// terms, and their top windows decided; a span whose every top window is whole is marked so.
template <bool kOrtho>
HWY_INLINE void TopRound(const ShadeContext& ctx, Staging& st, int total, const ChordSpan& chord) {
  AdaptivePoints& ap = st.adaptive;
  CoarsePoints& c = st.coarse;
  const float* tw = ap.queued_tw.data();
  c.resize(std::size_t(total + 2 * int(hn::Lanes(D()))));
  ap.lanes(std::size_t(total + int(hn::Lanes(D()))));
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    const QueuedSpan& q = ap.queue[i];
    if (q.top < 0) continue;
    const int count = q.span.count, last = count - 1, points = coarse_points(count, kTop);
    for (int k = 0; k < points; ++k) {
      c.tw[std::size_t(q.top + k)] = tw[q.tw + coarse_point(k, count, kTop)];
      const int p0 = k + 1 < points ? k * kTop : last;  // the lane that joins two spans: a safe read
      SetLane(ap, std::size_t(q.top + k), q.tw, p0, std::min(p0 + kTop, last), last, q.changes);
    }
    PointVaryings(q.a, q.b, c, points, q.top);
  }
  LightPoints<kOrtho>(ctx, c, total, true);
  DecideQueued(ap, c, total - 1, kTop, ctx.chord_tolerance, chord);
  ap.top_plans.resize(std::size_t(total));
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    QueuedSpan& q = ap.queue[i];
    if (q.top < 0) continue;
    const int last = q.span.count - 1, windows = coarse_points(q.span.count, kTop) - 1;
    // Every top window whole: plan_shading's plan would be the top points alone, and its bound
    // the largest of theirs.
    // Locals, not q's members: stored and reloaded each window they had been a chain through
    // memory (perf, horizon).
    bool whole = true;
    float whole_bound = 0.0f;
    for (int k = 0; k < windows; ++k) {
      const WindowPlan w = QueuedPlan(ap, ap.coverage[i], q.top + k, k * kTop, std::min(k * kTop + kTop, last), kTop);
      ap.top_plans[std::size_t(q.top + k)] = w;
      whole = whole && w.stride == kTop;
      whole_bound = std::max(whole_bound, w.bound_lsb);
    }
    q.whole = whole;
    q.whole_bound = whole_bound;
  }
}

// ShadeQueue's second round: the refined windows' points (refined_points) of the spans not whole,
// lit with their terms, and those windows decided.
template <bool kOrtho>
HWY_INLINE void RefinedRound(const ShadeContext& ctx, Staging& st, const ChordSpan& chord) {
  AdaptivePoints& ap = st.adaptive;
  CoarsePoints& cr = ap.refined;
  const float* tw = ap.queued_tw.data();
  int refined = 0;  // every span's from q.refined
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    QueuedSpan& q = ap.queue[i];
    q.refined = refined;
    if (q.top < 0 || q.whole) continue;
    refined_points(q.span.count, ap.top_plans.data() + q.top, ap.refined_at[i]);
    refined += ap.refined_at[i].count;
  }
  ap.sub_plans.resize(std::size_t(refined));
  if (refined == 0) return;
  cr.resize(std::size_t(refined + 2 * int(hn::Lanes(D()))));
  ap.lanes(std::size_t(refined + int(hn::Lanes(D()))));
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    const QueuedSpan& q = ap.queue[i];
    const RefinedPoints& r = ap.refined_at[i];
    if (q.top < 0 || q.whole || r.count == 0) continue;
    const int last = q.span.count - 1;
    for (int k = 0; k < r.count; ++k) {
      const std::size_t at = std::size_t(q.refined + k);
      cr.tw[at] = tw[q.tw + r.pixel[std::size_t(k)]];
      const int p0 = r.pixel[std::size_t(k)], p1 = k + 1 < r.count ? r.pixel[std::size_t(k) + 1] : p0;
      SetLane(ap, at, q.tw, p0, std::max(p0, p1), last, q.changes);
    }
    PointVaryings(q.a, q.b, cr, r.count, q.refined);
  }
  LightPoints<kOrtho>(ctx, cr, refined, true);
  // Pairs of refined windows' points; a span's halved or quartered top windows add their inner
  // points alone, so the queue may hold a single point and no pair.
  if (refined > 1) DecideQueued(ap, cr, refined - 1, kWindow, ctx.chord_tolerance, chord);
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    const QueuedSpan& q = ap.queue[i];
    if (q.top < 0 || q.whole) continue;
    const RefinedPoints& r = ap.refined_at[i];
    for (int k = 0; k + 1 < r.refined; ++k) {
      const int at = q.refined + k;
      ap.sub_plans[std::size_t(at)] = QueuedPlan(ap, ap.coverage[i], at, r.pixel[std::size_t(k)], r.pixel[std::size_t(k) + 1], kWindow);
    }
  }
}

// ShadeQueue's third round: each span's plan (plan_shading, the scalar code's own function) and
// the points it adds, lit.
template <bool kOrtho>
HWY_INLINE void PlanRound(const ShadeContext& ctx, Staging& st) {
  AdaptivePoints& ap = st.adaptive;
  CoarsePoints& e = ap.extra;
  int extras = 0;
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    QueuedSpan& q = ap.queue[i];
    q.extra = extras;
    if (q.top < 0 || q.whole) continue;
    const float* span_tw = ap.queued_tw.data() + q.tw;
    plan_shading(q.span.count, ap.top_plans.data() + q.top, ap.refined_at[i], ap.sub_plans.data() + q.refined,
                 [span_tw](int p) { return span_tw[p]; }, ap.plans[i]);
    extras += ap.plans[i].extras;
  }
  if (extras == 0) return;
  e.resize(std::size_t(extras + 2 * int(hn::Lanes(D()))));
  for (std::size_t i = 0; i < ap.queue.size(); ++i) {
    const QueuedSpan& q = ap.queue[i];
    const ShadingPlan& plan = ap.plans[i];
    if (q.top < 0 || q.whole || plan.extras == 0) continue;
    std::copy(plan.extra_tw.begin(), plan.extra_tw.begin() + plan.extras, e.tw.begin() + q.extra);
    PointVaryings(q.a, q.b, e, plan.extras, q.extra);
  }
  LightPoints<kOrtho>(ctx, e, extras);
}

// adaptive:TOL's queue of one triangle's long spans (ShadeSpanAdaptive; shade.cpp's shade_adaptive
// is the specification for each), in rounds that each take all the queue's spans a vector at a
// time (a span's few points and windows alone left most of a vector's lanes idle): the pixels
// each shows (Coverage: a span that shows none is not planned); the top points and windows
// (TopRound); the refined ones (RefinedRound); the plans (PlanRound); then each span's pixels
// (ShadeAdaptive). The lanes that join two spans, or two refined windows, are decided but never
// read.
template <bool kRecords, bool kOrtho>
void ShadeQueue(Staging& st, Image& frame) {
  AdaptivePoints& ap = st.adaptive;
  ap.shade_queue = nullptr;
  const std::size_t queued = ap.queue.size();
  const ShadeContext ctx = ap.queued_ctx;
  const SetupTriangle& t = *static_cast<const SetupTriangle*>(ap.queued_triangle);
  BeforeCoarseSpan(ctx, t, frame);
  if (ap.coverage.size() < queued) ap.coverage.resize(queued);
  if (ap.refined_at.size() < queued) ap.refined_at.resize(queued);
  if (ap.plans.size() < queued) ap.plans.resize(queued);
  int total = 0;  // the top points of the spans that show a pixel
  bool chord_known = false;  // the triangle's (ChordSpan): each span's own dn and dp go in its lanes
  for (std::size_t i = 0; i < queued; ++i) {
    QueuedSpan& q = ap.queue[i];
    q.top = Coverage(t, frame, q, ap.coverage[i]) ? total : -1;
    if (q.top < 0) continue;
    total += coarse_points(q.span.count, kTop);
    q.changes = span_changes(q.a, q.b);
    if (!chord_known) ap.chord = chord_span(q.a, q.b, *ctx.material, *ctx.lights, ctx.orthographic);
    chord_known = true;
  }
  if (total > 0) {
    TopRound<kOrtho>(ctx, st, total, ap.chord);
    RefinedRound<kOrtho>(ctx, st, ap.chord);
    PlanRound<kOrtho>(ctx, st);
    for (std::size_t i = 0; i < queued; ++i)
      if (ap.queue[i].top >= 0) ShadeAdaptive<kRecords, kOrtho>(t, i, st, frame);
  }
  ap.queue.clear();
  ap.queued_tw_count = 0;
  ap.queued_triangle = nullptr;
}

// One queued span's pixels after ShadeQueue's rounds: where its plan has no point but its top
// ones, rate:kTop's (CoarsePixels); else its windows lit at every pixel shaded as a span's pixels
// are (ShadeVectors: staged with other spans'), and each vector of the other pixels' colours
// interpolated between the points either side, each lane's taken by permutations of vectors loaded
// at the vector's first segment (a vector of pixels spans at most as many segments as it has
// lanes). t_w is the queue's copy of the span's.
template <bool kRecords, bool kOrtho>
void ShadeAdaptive(const SetupTriangle& t, std::size_t i, Staging& st, Image& frame) {
  const D d;
  const DI di;
  AdaptivePoints& ap = st.adaptive;
  const QueuedSpan& q = ap.queue[i];
  const ShadingPlan& plan = ap.plans[i];
  const SpanEnd &a = q.a, &b = q.b;
  const SpanPixels<float>& span = q.span;
  const float* tw = ap.queued_tw.data() + q.tw;
  const int x0 = q.x0, y = q.y, lanes = int(hn::Lanes(d)), count = span.count, last = count - 1;
  if (q.whole)  // the top points alone
    return CoarsePixels<InlineTw::None, kRecords>(t, a, b, span, tw, x0, y, std::min(255.0f, q.bound_lsb + q.whole_bound),
                                                  frame, st.coarse, kTop, nullptr, q.top);
  const float bound = std::min(255.0f, q.bound_lsb + plan.bound_lsb);  // as draw.cpp caps the t_w's
  const std::int32_t* lit_apart = nullptr;
  if (!plan.lit_from.empty()) {
    if (ap.lit_apart.size() < std::size_t(count + lanes)) ap.lit_apart.resize(std::size_t(count + lanes), 0);  // zeros between spans
    for (std::size_t run = 0; run < plan.lit_from.size(); ++run) {
      const int from = plan.lit_from[run], to = plan.lit_to[run];
      std::fill(ap.lit_apart.begin() + from, ap.lit_apart.begin() + to, -1);
      const SpanPixels<float> pixels{span.offset0 + float(from), span.inv_length, to - from, nullptr};
      ShadeVectors<VaryingPlanes::None, InlineTw::None, kRecords, kOrtho>(t, a, b, pixels, tw + from, x0 + from, y,
                                                                         q.bound_lsb, frame, st);
    }
    lit_apart = ap.lit_apart.data();
  }
  const int n = plan.points;
  CoarsePoints& all = ap.all;
  all.resize(std::size_t(n + 2 * lanes));
  ap.pixel.resize(std::size_t(n + 2 * lanes));
  ap.segment.resize(std::size_t(count + lanes));
  for (int j = 0; j < n; ++j) {
    const int from = plan.from[std::size_t(j)];
    const PointFrom kind = point_kind(from);
    const CoarsePoints& src = kind == PointFrom::Top ? st.coarse : kind == PointFrom::Refined ? ap.refined : ap.extra;
    const int base = kind == PointFrom::Top ? q.top : kind == PointFrom::Refined ? q.refined : q.extra;
    const std::size_t at = std::size_t(base + point_index(from));
    all.tw[std::size_t(j)] = src.tw[at];
    for (int k = 0; k < 3; ++k) all.colour[k][std::size_t(j)] = src.colour[k][at];
    ap.pixel[std::size_t(j)] = plan.pixel[std::size_t(j)];
  }
  for (int j = 0; j + 1 < n; ++j)
    std::fill(ap.segment.begin() + plan.pixel[std::size_t(j)], ap.segment.begin() + plan.pixel[std::size_t(j) + 1], j);
  SegmentInverses(all, 0, n);
  std::fill(ap.segment.begin() + last, ap.segment.begin() + count + lanes, n - 1);
  const std::size_t row = frame.index(0, y);
  const V yv = hn::Set(d, float(y));
  for (int i0 = 0; i0 < count; i0 += lanes) {
    PixelVector px = TestDepth(t, frame, row, x0, i0, count, yv);
    px.pass = PassingHere(px, lit_apart, i0);
    if (hn::AllFalse(d, px.pass)) continue;
    const auto pixel = hn::Add(hn::Iota(di, 0), hn::Set(di, i0));
    const std::size_t first = std::size_t(ap.segment[std::size_t(i0)]);
    const auto rel = hn::Sub(hn::LoadU(di, &ap.segment[std::size_t(i0)]), hn::Set(di, std::int32_t(first)));
    const auto here = hn::IndicesFromVec(d, rel);
    const V tw0 = hn::TableLookupLanes(hn::LoadU(d, &all.tw[first]), here);
    const V w = hn::MaskedLoad(px.inside, d, tw + i0);
    const V along = hn::Mul(hn::Sub(w, tw0), hn::TableLookupLanes(hn::LoadU(d, &all.inv[first]), here));
    const M point = hn::RebindMask(
        d, hn::Eq(pixel, hn::TableLookupLanes(hn::LoadU(di, &ap.pixel[first]), hn::IndicesFromVec(di, rel))));
    auto channel = [&](int k) {
      const V c0 = hn::TableLookupLanes(hn::LoadU(d, &all.colour[k][first]), here);
      const V c1 = hn::TableLookupLanes(hn::LoadU(d, &all.colour[k][first + 1]), here);
      return hn::IfThenElse(point, c0, hn::Add(c0, hn::Mul(along, hn::Sub(c1, c0))));
    };
    WriteDepthAndRecords<kRecords>(t, px, bound, frame);
    WriteColour(V3{channel(0), channel(1), channel(2)}, px, frame);
  }
  for (std::size_t run = 0; run < plan.lit_from.size(); ++run)  // zeros again for the next span
    std::fill(ap.lit_apart.begin() + plan.lit_from[run], ap.lit_apart.begin() + plan.lit_to[run], 0);
}

