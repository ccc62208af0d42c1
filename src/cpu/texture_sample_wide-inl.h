// The float path of texture_sample.cpp (MESA-TEXTURES.md section 5: sRGB or MIRRORED_REPEAT), a
// vector of pixels at a time, for a run of pixels that share one ReadPlan (their fractions their
// own): the same steps in the same order and rounding, every conversion's NaN and out-of-range
// lanes made INT_MIN as the scalar code makes them, std::min and std::max with their comparisons.
// tests/test_wide.cpp holds it to sample_texture bit for bit.
// A textual part of shade_wide.cpp, which includes it inside its Highway target namespace once for
// each target (foreach_target), so it has no include guard and includes nothing itself:
// shade_wide.cpp stays the one file that includes Highway. It uses its types (D, DI, V, M),
// StdMax and UnpackRgba8.
// NOLINT(build/header_guard)

namespace texture_wide {

using VI = hn::Vec<DI>;

// cvttps2dq with the scalar code's rule: INT_MIN for a NaN or a value outside [-2^31, 2^31). On
// x86 that is the instruction's own result, taken as it is: Highway's ConvertTo fixes it up to
// saturate, which the tests below then undid, eight operations for one.
HWY_INLINE VI TruncToInt(V x) {
#if HWY_TARGET == HWY_AVX3
  return VI{_mm512_cvttps_epi32(x.raw)};
#elif HWY_TARGET == HWY_AVX2
  return VI{_mm256_cvttps_epi32(x.raw)};
#else
  const D d;
  const M in = hn::And(hn::Ge(x, hn::Set(d, -2147483648.0f)), hn::Lt(x, hn::Set(d, 2147483648.0f)));
  return hn::IfThenElse(hn::RebindMask(DI(), in), hn::ConvertTo(DI(), hn::IfThenElseZero(in, x)),
                        hn::Set(DI(), INT32_MIN));
#endif
}
HWY_INLINE VI FloorToInt(V x) { return TruncToInt(hn::Floor(x)); }
// std::min(a, b): b < a ? b : a.
HWY_INLINE V StdMin(V a, V b) { return hn::IfThenElse(hn::Lt(b, a), b, a); }
HWY_INLINE VI Clamp(VI v, int lo, int hi) { return hn::Min(hn::Max(v, hn::Set(DI(), lo)), hn::Set(DI(), hi)); }

// |2 (s/2 - nearbyint(s/2))|, NaN -> 0 (ties to even).
HWY_INLINE V Mirror(V s) {
  const D d;
  const V m = hn::Mul(hn::Set(d, 0.5f), s);
  const V r = hn::Abs(hn::Mul(hn::Set(d, 2.0f), hn::Sub(m, hn::Round(m))));
  return hn::IfThenZeroElse(hn::IsNaN(r), r);
}

// One level's texels and size along each axis; pot: the base level's (texture_sample.cpp's Axes).
struct Level {
  const std::int32_t* texels;
  int w, h;
};

HWY_INLINE VI NearestAxis(V s, int w, bool pot, Wrap wrap) {
  const D d;
  const V wf = hn::Set(d, float(w));
  switch (wrap) {
    case Wrap::Repeat:
      if (pot) return hn::And(FloorToInt(hn::Mul(s, wf)), hn::Set(DI(), w - 1));
      return TruncToInt(hn::Mul(StdMin(hn::Sub(s, hn::Floor(s)), hn::Set(d, std::bit_cast<float>(0x3F7FFFFFu))), wf));
    case Wrap::ClampToEdge: return Clamp(TruncToInt(hn::Mul(s, wf)), 0, w - 1);
    case Wrap::MirroredRepeat: return hn::Min(TruncToInt(hn::Mul(Mirror(s), wf)), hn::Set(DI(), w - 1));
  }
  return hn::Zero(DI());
}

struct Tap {
  VI i0, i1;
  V weight;
};

HWY_INLINE Tap LinearAxis(V s, int w, bool pot, Wrap wrap) {
  const D d;
  const DI di;
  const V wf = hn::Set(d, float(w)), half = hn::Set(d, 0.5f), zero = hn::Zero(d);
  const VI last = hn::Set(di, w - 1), one = hn::Set(di, 1);
  Tap tap;
  switch (wrap) {
    case Wrap::Repeat:
      if (pot) {
        const V c = hn::Sub(hn::Mul(s, wf), half), f = hn::Floor(c);
        const VI i = TruncToInt(f);
        tap.i0 = hn::And(i, last);
        tap.i1 = hn::And(hn::Add(i, one), last);
        tap.weight = hn::Sub(c, f);
      } else {
        const V c = hn::Sub(hn::Mul(hn::Sub(s, hn::Floor(s)), wf), half), f = hn::Floor(c);
        tap.weight = hn::Sub(c, f);
        tap.i0 = hn::IfThenElse(hn::RebindMask(di, hn::Lt(c, zero)), last, TruncToInt(f));
        tap.i1 = hn::IfThenElse(hn::Ne(tap.i0, last), hn::Add(tap.i0, one), hn::Zero(di));
      }
      break;
    case Wrap::ClampToEdge: {
      const V c = StdMax(hn::Sub(StdMin(hn::Mul(s, wf), wf), half), zero), f = hn::Floor(c);
      tap.i0 = TruncToInt(f);
      tap.weight = hn::Sub(c, f);
      tap.i1 = hn::Min(hn::Add(tap.i0, one), last);
      break;
    }
    case Wrap::MirroredRepeat: {
      const V c = hn::Sub(hn::Mul(Mirror(s), wf), half), f = hn::Floor(c);
      const VI i = TruncToInt(f);
      tap.weight = hn::Sub(c, f);
      tap.i0 = hn::Max(i, hn::Zero(di));
      tap.i1 = hn::Min(hn::Add(i, one), last);
      break;
    }
  }
  return tap;
}

struct V4 {
  V c[4];
};

// srgb_decode_table()[c] computed rather than looked up, from SrgbDecode's constants
// (texture_sample.h): a few fused multiply-adds cost less than a gather.
HWY_INLINE V SrgbDecodeLanes(VI c8) {
  const D d;
  using K = SrgbDecode;
  const V x = hn::ConvertTo(d, c8), x2 = hn::Mul(x, x);
  const V poly = hn::MulAdd(hn::MulAdd(x2, hn::Set(d, K::kC3), hn::Set(d, K::kC1)), x,
                            hn::MulAdd(x2, hn::Set(d, K::kC2), hn::Set(d, K::kC0)));
  return hn::IfThenElse(hn::Le(x, hn::Set(d, K::kLinearUpTo)), hn::Mul(x, hn::Set(d, K::kLow)), poly);
}

// fetch8: the texels at (x, y), indices clamped into the level.
HWY_INLINE VI Fetch(const Level& l, VI x, VI y) {
  const DI di;
  x = Clamp(x, 0, l.w - 1), y = Clamp(y, 0, l.h - 1);
  return hn::GatherIndex(di, l.texels, hn::Add(hn::Mul(y, hn::Set(di, l.w)), x));
}

// A linear filter's two texels of a row, (x0, y) and (x1, y), as two Fetch would give them. Where
// the level is two texels wide or more, one 64-bit gather takes the pair (p, p + 1), p =
// min(x0, w - 2) (in the level always), which holds x0 and, but across a REPEAT edge, x1; a
// 32-bit gather takes x1 in the vectors with a lane across it. Half the elements gathered:
// waiting on gathers was most of a textured pixel's reads (perf, MultiUVTest).
struct Pair {
  VI a, b;
};
HWY_INLINE Pair FetchPair(const Level& l, VI x0, VI x1, VI y) {
  const DI di;
#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128
  return {Fetch(l, x0, y), Fetch(l, x1, y)};
#else
  if (l.w < 2) return {Fetch(l, x0, y), Fetch(l, x1, y)};
  x0 = Clamp(x0, 0, l.w - 1), x1 = Clamp(x1, 0, l.w - 1);
  const VI row = hn::Mul(Clamp(y, 0, l.h - 1), hn::Set(di, l.w));
  const VI p = hn::Min(x0, hn::Set(di, l.w - 2)), at = hn::Add(row, p);
  const hn::Half<DI> dh;
  const hn::Repartition<std::int64_t, DI> d64;
  const auto* base = reinterpret_cast<const std::int64_t*>(l.texels);
  const auto lower = hn::GatherOffset(d64, base, hn::ShiftLeft<2>(hn::PromoteTo(d64, hn::LowerHalf(dh, at))));
  const auto upper = hn::GatherOffset(d64, base, hn::ShiftLeft<2>(hn::PromoteTo(d64, hn::UpperHalf(dh, at))));
  const VI first = hn::ConcatEven(di, hn::BitCast(di, upper), hn::BitCast(di, lower));  // the texels at p
  const VI second = hn::ConcatOdd(di, hn::BitCast(di, upper), hn::BitCast(di, lower));  // at p + 1
  const auto b_first = hn::Eq(x1, p), b_in_pair = hn::Or(b_first, hn::Eq(x1, hn::Add(p, hn::Set(di, 1))));
  Pair out{hn::IfThenElse(hn::Eq(x0, p), first, second), hn::IfThenElse(b_first, first, second)};
  if (!hn::AllTrue(di, b_in_pair)) out.b = hn::IfThenElse(b_in_pair, out.b, hn::GatherIndex(di, l.texels, hn::Add(row, x1)));
  return out;
#endif
}

// Decode: the sRGB table for r, g, b of an sRGB image, else c * fl(1 / 255).
HWY_INLINE V4 Decode(VI texel, bool srgb) {
  const D d;
  const V inv255 = hn::Set(d, std::bit_cast<float>(0x3B808081u));
  const Rgba8Lanes c8 = UnpackRgba8(texel);
  V4 out;
  for (int k = 0; k < 4; ++k)
    out.c[k] = srgb && k < 3 ? SrgbDecodeLanes(c8.c[k]) : hn::Mul(hn::ConvertTo(d, c8.c[k]), inv255);
  return out;
}
HWY_INLINE V4 Texel(const Level& l, VI x, VI y, bool srgb) { return Decode(Fetch(l, x, y), srgb); }

// fma(w, b - a, a) per channel.
HWY_INLINE V4 Lerp(V w, const V4& a, const V4& b) {
  V4 c;
  for (int k = 0; k < 4; ++k) c.c[k] = hn::MulAdd(w, hn::Sub(b.c[k], a.c[k]), a.c[k]);
  return c;
}

HWY_INLINE V4 FilterLevel(const Level& l, const Sampler& smp, bool pot_w, bool pot_h, bool srgb,
                          const ReadPlan& plan, V s, V t) {
  const D d;
  if (plan.filter == Filter::Nearest)
    return Texel(l, NearestAxis(s, l.w, pot_w, smp.wrap_s), NearestAxis(t, l.h, pot_h, smp.wrap_t), srgb);
  Tap x = LinearAxis(s, l.w, pot_w, smp.wrap_s), y = LinearAxis(t, l.h, pot_h, smp.wrap_t);
  if (plan.emulate_nearest) {
    const V half = hn::Set(d, 0.5f), one = hn::Set(d, 1.0f);
    x.weight = hn::IfThenElseZero(hn::Gt(x.weight, half), one);
    y.weight = hn::IfThenElseZero(hn::Gt(y.weight, half), one);
  }
  const Pair p0 = FetchPair(l, x.i0, x.i1, y.i0), p1 = FetchPair(l, x.i0, x.i1, y.i1);
  const V4 r0 = Lerp(x.weight, Decode(p0.a, srgb), Decode(p0.b, srgb));
  const V4 r1 = Lerp(x.weight, Decode(p1.a, srgb), Decode(p1.b, srgb));
  return Lerp(y.weight, r0, r1);
}


// The 8-bit path (section 4: linear RGBA8 with REPEAT or CLAMP_TO_EDGE), nearest_aos and
// linear_aos of texture_sample.cpp: round_to_int is cvtps2dq, INT_MIN out of range.
HWY_INLINE VI RoundToInt(V x) { return TruncToInt(hn::Round(x)); }

// REPEAT as the float path's (the two paths' nearest differ only at CLAMP_TO_EDGE: floor, not trunc).
HWY_INLINE VI NearestAxis8(V s, int w, bool pot, Wrap wrap) {
  if (wrap == Wrap::Repeat) return NearestAxis(s, w, pot, wrap);
  return Clamp(FloorToInt(hn::Mul(s, hn::Set(D(), float(w)))), 0, w - 1);
}

struct Tap8 {
  VI i0, i1, weight;
};

HWY_INLINE Tap8 LinearAxis8(V s, int w, bool pot, Wrap wrap) {
  const D d;
  const DI di;
  const VI last = hn::Set(di, w - 1), one = hn::Set(di, 1), byte = hn::Set(di, 255), half = hn::Set(di, 128);
  Tap8 tap;
  if (wrap == Wrap::Repeat && !pot) {
    const VI ui = hn::Sub(RoundToInt(hn::Mul(hn::Mul(hn::Sub(s, hn::Floor(s)), hn::Set(d, float(w))), hn::Set(d, 256.0f))), half);
    tap.weight = hn::And(ui, byte);
    VI x0 = hn::ShiftRight<8>(ui);
    x0 = hn::IfThenElse(hn::Lt(x0, hn::Zero(di)), last, x0);
    x0 = hn::Min(x0, last);
    tap.i0 = x0;
    tap.i1 = hn::IfThenElse(hn::Ne(x0, last), hn::Add(x0, one), hn::Zero(di));
    return tap;
  }
  const VI ui = hn::Sub(RoundToInt(hn::Mul(s, hn::Set(d, float(w << 8)))), half);
  const VI xi = hn::ShiftRight<8>(ui);  // arithmetic
  tap.weight = hn::And(ui, byte);
  if (wrap == Wrap::Repeat) {
    tap.i0 = hn::And(xi, last);
    tap.i1 = hn::IfThenElse(hn::Eq(tap.i0, last), hn::Zero(di), hn::Add(tap.i0, one));
  } else {
    tap.i0 = Clamp(xi, 0, w - 1);
    const auto inside = hn::And(hn::Gt(xi, hn::Set(di, -1)), hn::Lt(xi, last));  // 0 <= xi < w - 1
    tap.i1 = hn::IfThenElse(inside, hn::Add(tap.i0, one), tap.i0);
  }
  return tap;
}

using C4 = Rgba8Lanes;  // a texel's channels, and their lerps
HWY_INLINE C4 Texel8(const Level& l, VI x, VI y) { return UnpackRgba8(Fetch(l, x, y)); }

// lerp8(w, a, b) = a + ((w (b - a) + 128) >> 8), arithmetic shift.
HWY_INLINE C4 Lerp8(VI w, const C4& a, const C4& b) {
  const VI half = hn::Set(DI(), 128);
  C4 c;
  for (int k = 0; k < 4; ++k) c.c[k] = hn::Add(a.c[k], hn::ShiftRight<8>(hn::Add(hn::Mul(w, hn::Sub(b.c[k], a.c[k])), half)));
  return c;
}

HWY_INLINE C4 FilterLevel8(const Level& l, const Sampler& smp, bool pot_w, bool pot_h, Filter filter, V s, V t) {
  if (filter == Filter::Nearest) return Texel8(l, NearestAxis8(s, l.w, pot_w, smp.wrap_s), NearestAxis8(t, l.h, pot_h, smp.wrap_t));
  const Tap8 x = LinearAxis8(s, l.w, pot_w, smp.wrap_s), y = LinearAxis8(t, l.h, pot_h, smp.wrap_t);
  const Pair p0 = FetchPair(l, x.i0, x.i1, y.i0), p1 = FetchPair(l, x.i0, x.i1, y.i1);
  const C4 r0 = Lerp8(x.weight, UnpackRgba8(p0.a), UnpackRgba8(p0.b));
  const C4 r1 = Lerp8(x.weight, UnpackRgba8(p1.a), UnpackRgba8(p1.b));
  return Lerp8(y.weight, r0, r1);
}

}  // namespace texture_wide

// The reads of pixels [0, n) of a run of one plan (WideTextureReads, texture_sample.h), on the
// path llvmpipe takes for this image and sampler (reads_float_path).
void SampleRun(const TextureView& image, const Sampler& smp, bool srgb, const ReadPlan& plan, const float* s, const float* t,
               const float* fraction, int n, float* const out[4]) {
  namespace tw = texture_wide;
  const D d;
  const int lanes = int(hn::Lanes(d));
  const int w0 = image.levels[0].width, h0 = image.levels[0].height;
  const bool pot_w = (w0 & (w0 - 1)) == 0, pot_h = (h0 & (h0 - 1)) == 0;
  auto level = [&](int k) {
    const TextureLevelView& l = image.levels[std::size_t(k)];
    return tw::Level{reinterpret_cast<const std::int32_t*>(l.rgba), std::max(1, w0 >> k), std::max(1, h0 >> k)};
  };
  const tw::Level l0 = level(plan.level0), l1 = plan.mip_lerp ? level(plan.level1) : l0;
  if (reads_float_path(smp, srgb)) {
    for (int j = 0; j < n; j += lanes) {
      const V sj = hn::LoadU(d, s + j), tj = hn::LoadU(d, t + j);
      tw::V4 c = tw::FilterLevel(l0, smp, pot_w, pot_h, srgb, plan, sj, tj);
      if (plan.mip_lerp) c = tw::Lerp(hn::LoadU(d, fraction + j), c, tw::FilterLevel(l1, smp, pot_w, pot_h, srgb, plan, sj, tj));
      for (int k = 0; k < 4; ++k) hn::StoreU(c.c[k], d, out[k] + j);
    }
    return;
  }
  const V inv255 = hn::Set(d, std::bit_cast<float>(0x3B808081u));
  for (int j = 0; j < n; j += lanes) {
    const V sj = hn::LoadU(d, s + j), tj = hn::LoadU(d, t + j);
    tw::C4 c = tw::FilterLevel8(l0, smp, pot_w, pot_h, plan.filter, sj, tj);
    if (plan.mip_lerp) {  // fptosi(fraction * 256)
      const auto f8 = tw::TruncToInt(hn::Mul(hn::LoadU(d, fraction + j), hn::Set(d, 256.0f)));
      c = tw::Lerp8(f8, c, tw::FilterLevel8(l1, smp, pot_w, pot_h, plan.filter, sj, tj));
    }
    for (int k = 0; k < 4; ++k) hn::StoreU(hn::Mul(hn::ConvertTo(d, c.c[k]), inv255), d, out[k] + j);
  }
}

// quad_lod of a row's quads (WideQuadLods, texture_sample.h): the coordinates at each quad's TL,
// TR and BL pixels as fma(dady, y, fma(dadx, x, a0)) (times 1 / the 1/w plane's), then the
// derivatives, rho^2, the exponent's and mantissa's LOD and the levels, each step quad_lod's.
void QuadLodsRow(const CoordPlanes& planes, const TextureView& image, const Sampler& smp, int qx0, int qy, int quads,
                 QuadLod* out) {
  namespace tw = texture_wide;
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const MipFilter mip = image.levels.size() <= 1 ? MipFilter::None : smp.mip;
  if (smp.min == smp.mag && mip == MipFilter::None) {  // no LOD at all
    std::fill(out, out + quads, QuadLod{});
    return;
  }
  const int last = int(image.levels.size()) - 1;
  auto plane = [&](const float (&p)[3], V x, V y) {
    return hn::MulAdd(hn::Set(d, p[2]), y, hn::MulAdd(hn::Set(d, p[1]), x, hn::Set(d, p[0])));
  };
  const V one = hn::Set(d, 1.0f), W = hn::Set(d, float(image.levels[0].width)), H = hn::Set(d, float(image.levels[0].height));
  const V y0 = hn::Set(d, float(qy)), y1 = hn::Set(d, float(qy + 1));
  HWY_ALIGN std::int32_t level0[16], level1[16], minified[16];
  HWY_ALIGN float fraction[16];
  for (int q = 0; q < quads; q += lanes) {
    const V x0 = hn::ConvertTo(d, hn::Add(hn::Set(di, qx0 + 2 * q), hn::Mul(hn::Iota(di, 0), hn::Set(di, 2))));
    const V x1 = hn::Add(x0, one);
    V s[3], t[3];
    const V xs[3] = {x0, x1, x0}, ys[3] = {y0, y0, y1};
    for (int i = 0; i < 3; ++i) {
      if (planes.perspective) {
        const V w = hn::Div(one, plane(planes.oow, xs[i], ys[i]));
        s[i] = hn::Mul(plane(planes.s, xs[i], ys[i]), w), t[i] = hn::Mul(plane(planes.t, xs[i], ys[i]), w);
      } else {
        s[i] = plane(planes.s, xs[i], ys[i]), t[i] = plane(planes.t, xs[i], ys[i]);
      }
    }
    const V a = hn::Mul(hn::Sub(s[1], s[0]), W), b = hn::Mul(hn::Sub(s[2], s[0]), W);
    const V c = hn::Mul(hn::Sub(t[1], t[0]), H), dd = hn::Mul(hn::Sub(t[2], t[0]), H);
    const V rho2 = StdMax(hn::Add(hn::Mul(a, a), hn::Mul(c, c)), hn::Add(hn::Mul(b, b), hn::Mul(dd, dd)));
    const auto bits = hn::BitCast(di, rho2);
    const auto exponent = hn::And(hn::ShiftRight<23>(bits), hn::Set(di, 255));
    auto l0 = hn::Zero(di), l1 = hn::Zero(di);
    V f = hn::Zero(d);
    M minify;
    if (mip != MipFilter::Linear) {  // lp_build_ilog2_sqrt: iround(log2 rho)
      minify = hn::Gt(rho2, one);
      if (mip == MipFilter::Nearest) l0 = l1 = tw::Clamp(hn::ShiftRight<1>(hn::Sub(exponent, hn::Set(di, 126))), 0, last);
    } else {
      const V mantissa = hn::BitCast(d, hn::Or(hn::And(bits, hn::Set(di, 0x7FFFFF)), hn::Set(di, 0x3F800000)));
      const V lod = hn::Mul(hn::Add(hn::ConvertTo(d, hn::Sub(exponent, hn::Set(di, 128))), mantissa), hn::Set(d, 0.5f));
      minify = hn::Gt(lod, hn::Zero(d));
      const V fl = hn::Floor(lod);
      l0 = tw::TruncToInt(fl), l1 = hn::Add(l0, hn::Set(di, 1));
      f = hn::Sub(lod, fl);
      const auto below = hn::Lt(l0, hn::Zero(di));  // then beyond, of the l0 that leaves, as quad_lod's two ifs
      l0 = hn::IfThenElse(below, hn::Zero(di), l0), l1 = hn::IfThenElse(below, hn::Zero(di), l1);
      f = hn::IfThenZeroElse(hn::RebindMask(d, below), f);
      const auto beyond = hn::Gt(l0, hn::Set(di, last - 1));  // l0 >= last
      l0 = hn::IfThenElse(beyond, hn::Set(di, last), l0), l1 = hn::IfThenElse(beyond, hn::Set(di, last), l1);
      f = hn::IfThenZeroElse(hn::RebindMask(d, beyond), f);
    }
    hn::Store(l0, di, level0), hn::Store(l1, di, level1), hn::Store(f, d, fraction);
    hn::Store(hn::IfThenElseZero(hn::RebindMask(di, minify), hn::Set(di, 1)), di, minified);
    for (int k = 0; k < lanes && q + k < quads; ++k) out[q + k] = {minified[k] != 0, level0[k], level1[k], fraction[k]};
  }
}
