// The lighting of the wide shade kernel: phong_as<float> (core/lighting.cpp) and the shader math
// it calls (shader_math.h: dot, normalize, llvmpipe's pow), on vectors of pixels, each step the
// scalar step. A textual part of shade_wide.cpp, which includes it inside its Highway target
// namespace once for each target (foreach_target), so it has no include guard and includes
// nothing itself: shade_wide.cpp stays the one file that includes Highway. It uses its types
// (D, DI, V, M, V3).
// NOLINT(build/header_guard)

// std::max(a, b) and std::clamp(v, lo, hi), with their comparisons.
HWY_INLINE V StdMax(V a, V b) { return hn::IfThenElse(hn::Lt(a, b), b, a); }
HWY_INLINE V StdClamp(V v, V lo, V hi) { return hn::IfThenElse(hn::Lt(v, lo), lo, hn::IfThenElse(hn::Lt(hi, v), hi, v)); }
HWY_INLINE V Dot(const V3& a, const V3& b) {  // (z*z' + y*y') + x*x', shader_math.h
  return hn::Add(hn::Add(hn::Mul(a.z, b.z), hn::Mul(a.y, b.y)), hn::Mul(a.x, b.x));
}
HWY_INLINE V3 Scale(const V3& a, V s) { return {hn::Mul(a.x, s), hn::Mul(a.y, s), hn::Mul(a.z, s)}; }
HWY_INLINE V3 Normalize(const V3& v) {
  const D d;
  return Scale(v, hn::Div(hn::Set(d, 1.0f), hn::Sqrt(Dot(v, v))));
}

// lp_build_polynomial: fma(x2, acc, c_i) over even and odd coefficients, fma(odd, x, even).
template <int N>
HWY_INLINE V Polynomial(V x, const float (&c)[N]) {
  const D d;
  const V x2 = hn::Mul(x, x);
  V even = hn::Set(d, c[(N - 1) % 2 == 0 ? N - 1 : N - 2]);
  V odd = hn::Set(d, c[(N - 1) % 2 == 1 ? N - 1 : N - 2]);
  for (int i = N - 3; i >= 0; --i) {
    if (i % 2 == 0) even = hn::MulAdd(x2, even, hn::Set(d, c[i]));
    else odd = hn::MulAdd(x2, odd, hn::Set(d, c[i]));
  }
  return hn::MulAdd(odd, x, even);
}


// llvmpipe_pow of shader_math.cpp, each lane's exponent its own (a textured pixel's, phong_at).
HWY_INLINE V Pow(V x, V y) {
  const D d;
  const DI di;
  const auto bits = hn::BitCast(di, x);
  const V exponent = hn::ConvertTo(d, hn::Sub(hn::ShiftRight<23>(hn::And(bits, hn::Set(di, 0x7f800000))), hn::Set(di, 127)));
  const V mantissa = hn::BitCast(d, hn::Or(hn::And(bits, hn::Set(di, 0x007fffff)), hn::Set(di, 0x3f800000)));
  const V one = hn::Set(d, 1.0f);
  const V m = hn::Div(hn::Sub(mantissa, one), hn::Add(mantissa, one));
  V log2 = hn::MulAdd(m, Polynomial(hn::Mul(m, m), kLlvmpipeLog2Poly), exponent);
  const V inf = hn::Set(d, std::numeric_limits<float>::infinity());
  log2 = hn::IfThenElse(hn::Ge(x, inf), inf, log2);
  log2 = hn::IfThenElse(hn::Eq(x, hn::Zero(d)), hn::Neg(inf), log2);
  log2 = hn::IfThenElse(hn::Lt(x, hn::Zero(d)), hn::Set(d, std::numeric_limits<float>::quiet_NaN()), log2);
  // exp2(log2 * y): NaN stays NaN; else clamped to [-126.99999, 128].
  const V e = hn::Mul(log2, y);
  const V clamped = hn::Max(hn::Min(e, hn::Set(d, 128.0f)), hn::Set(d, -126.99999f));
  const V floor_e = hn::Floor(clamped);
  const V fraction = hn::Sub(clamped, floor_e);
  // 2^floor_e from its biased exponent floor_e + 127, an integer in [0, 255]: added to 2^23 it
  // lies in the sum's low mantissa bits, which the shift moves into the exponent's (no
  // float-to-int conversion and its overflow fix-up; a NaN's lanes take e below).
  const V biased = hn::Add(floor_e, hn::Set(d, 8388608.0f + 127.0f));
  const V scale = hn::BitCast(d, hn::ShiftLeft<23>(hn::BitCast(di, biased)));
  const V exp2 = hn::IfThenElse(hn::IsNaN(e), e, hn::Mul(scale, Polynomial(fraction, kLlvmpipeExp2Poly)));
  return hn::IfThenZeroElse(hn::Lt(hn::Abs(x), hn::Set(d, FLT_MIN)), exp2);  // 0 where x == 0 (denormals too)
}

HWY_INLINE V Pow(V x, float y) { return Pow(x, hn::Set(D(), y)); }

// The coefficients Phong lights with: one material for every lane (a draw's), or each lane's own
// (LaneMaterials: a textured pixel's, phong_at), loaded from arrays at `at`.
struct UniformMaterial {
  const PhongMaterial& m;
  HWY_INLINE V3 ambient(int) const { const D d; return {hn::Set(d, m.ambient.x), hn::Set(d, m.ambient.y), hn::Set(d, m.ambient.z)}; }
  HWY_INLINE V3 diffuse(int) const { const D d; return {hn::Set(d, m.diffuse.x), hn::Set(d, m.diffuse.y), hn::Set(d, m.diffuse.z)}; }
  HWY_INLINE V3 specular(int) const { const D d; return {hn::Set(d, m.specular.x), hn::Set(d, m.specular.y), hn::Set(d, m.specular.z)}; }
  HWY_INLINE V shininess(int) const { return hn::Set(D(), m.shininess); }
};
struct LaneMaterials {
  const MaterialPixels& px;
  std::size_t at;
  HWY_INLINE V3 load(const std::vector<float> (&c)[3], int k) const {
    const D d;
    const std::size_t i = at + std::size_t(k) * hn::Lanes(d);
    return {hn::LoadU(d, c[0].data() + i), hn::LoadU(d, c[1].data() + i), hn::LoadU(d, c[2].data() + i)};
  }
  HWY_INLINE V3 ambient(int k) const { return load(px.ambient, k); }
  HWY_INLINE V3 diffuse(int k) const { return load(px.diffuse, k); }
  HWY_INLINE V3 specular(int k) const { return load(px.specular, k); }
  HWY_INLINE V shininess(int k) const { return hn::LoadU(D(), px.shininess.data() + at + std::size_t(k) * hn::Lanes(D())); }
};

// phong_as<float> of core/lighting.cpp, on K vectors of pixels at once: every step is taken for
// each of the K vectors in turn before the next step, so that the processor finds K independent
// chains of divisions, square roots and pow polynomials side by side in its window; one vector's
// lighting, hundreds of instructions long, is one chain (corridor: 97 instructions a pixel,
// callgrind, at about 1.4 a cycle). Each lane still takes the scalar code's operations in order.
// Where `terms` is given, each light's N.L and max(R.V, 0) of vector k are stored at
// terms->ndl[light] + terms->at + k * lanes (and rdv only where a lane is lit), as phong_as
// gives them (adaptive:TOL's plan, shading_plan.h).
struct LightTerms {
  float* const* ndl;
  float* const* rdv;
  float* const* distance;  // |light - position| of point lights (its square root of dist2)
  float* position_length;  // |position|, as normalize(-p) takes it (perspective)
  float* normal_length;    // |normal| before Normalize (Light)
  std::size_t at;
};
// With kSums, light_sums_as instead: c the diffuse sums and *specular_sums the specular ones, each
// light's att * colour times N.L and times the power (no material: rate:N's textured points).
template <bool kOrtho, int K, class Material = UniformMaterial, bool kSums = false>
HWY_INLINE void Phong(const Material& mat, const std::vector<EyeLight>& lights, const V3 (&n)[K], const V3 (&p)[K],
                      V3 (&c)[K], const LightTerms* terms = nullptr, V3 (*specular_sums)[K] = nullptr) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  V3 v[K];
  const std::size_t lanes = hn::Lanes(d);
  for (int k = 0; k < K; ++k) {
    if constexpr (kOrtho) {
      v[k] = V3{zero, zero, one};
    } else {  // Normalize, its length kept
      const V3 to_eye{hn::Neg(p[k].x), hn::Neg(p[k].y), hn::Neg(p[k].z)};
      const V length = hn::Sqrt(Dot(to_eye, to_eye));
      if (terms) hn::StoreU(length, d, terms->position_length + terms->at + std::size_t(k) * lanes);
      v[k] = Scale(to_eye, hn::Div(one, length));
    }
    if constexpr (kSums) c[k] = (*specular_sums)[k] = V3{zero, zero, zero};
    else c[k] = mat.ambient(k);
  }
  int index = 0;
  for (const EyeLight& light : lights) {
    const int li = index++;
    V3 l[K];
    V att[K];
    for (int k = 0; k < K; ++k) {
      l[k] = {hn::Set(d, light.to_light.x), hn::Set(d, light.to_light.y), hn::Set(d, light.to_light.z)};
      att[k] = one;
    }
    if (light.type != 0) {
      for (int k = 0; k < K; ++k) {
        const V3 dv{hn::Sub(hn::Set(d, light.position.x), p[k].x), hn::Sub(hn::Set(d, light.position.y), p[k].y),
                    hn::Sub(hn::Set(d, light.position.z), p[k].z)};
        const V dist2 = Dot(dv, dv), distance = hn::Sqrt(dist2);
        if (terms) hn::StoreU(distance, d, terms->distance[li] + terms->at + std::size_t(k) * lanes);
        l[k] = Scale(dv, hn::Div(one, distance));
        att[k] = hn::Div(one, StdMax(dist2, hn::Set(d, 1e-8f)));
        if (light.range > 0.0f) {
          const V r = hn::Div(dist2, hn::Set(d, light.range * light.range));
          const V window = StdClamp(hn::Sub(one, hn::Mul(r, r)), zero, one);
          att[k] = hn::Mul(att[k], hn::Mul(window, window));
        }
      }
      if (light.type == 2) {
        const V3 sd{hn::Set(d, light.spot_direction.x), hn::Set(d, light.spot_direction.y), hn::Set(d, light.spot_direction.z)};
        const float width = std::max(light.cos_inner - light.cos_outer, 1e-4f);
        for (int k = 0; k < K; ++k) {
          const V cd = Dot(sd, V3{hn::Neg(l[k].x), hn::Neg(l[k].y), hn::Neg(l[k].z)});
          const V f = StdClamp(hn::Div(hn::Sub(cd, hn::Set(d, light.cos_outer)), hn::Set(d, width)), zero, one);
          att[k] = hn::Mul(att[k], hn::Mul(f, f));
        }
      }
    }
    V ndl[K];
    M lit[K];
    bool any = false;
    for (int k = 0; k < K; ++k) {
      ndl[k] = Dot(n[k], l[k]);
      lit[k] = hn::Gt(ndl[k], zero);
      any = any || !hn::AllFalse(d, lit[k]);
      if (terms) hn::StoreU(ndl[k], d, terms->ndl[li] + terms->at + std::size_t(k) * lanes);
    }
    if (!any) continue;  // a vector none of whose lanes is lit keeps its colour below in any case
    V pw[K];
    for (int k = 0; k < K; ++k) {
      const V two_ndl = hn::Mul(hn::Set(d, 2.0f), ndl[k]);
      const V3 r{hn::Sub(hn::Mul(two_ndl, n[k].x), l[k].x), hn::Sub(hn::Mul(two_ndl, n[k].y), l[k].y),
                 hn::Sub(hn::Mul(two_ndl, n[k].z), l[k].z)};
      const V rdv = StdMax(Dot(r, v[k]), zero);
      if (terms) hn::StoreU(rdv, d, terms->rdv[li] + terms->at + std::size_t(k) * lanes);
      pw[k] = Pow(rdv, mat.shininess(k));
    }
    if constexpr (kSums) {
      for (int k = 0; k < K; ++k) {
        auto add = [&](V& diffuse, V& specular_sum, float colour) {
          const V lit_colour = hn::Mul(att[k], hn::Set(d, colour));
          diffuse = hn::IfThenElse(lit[k], hn::Add(diffuse, hn::Mul(lit_colour, ndl[k])), diffuse);
          specular_sum = hn::IfThenElse(lit[k], hn::Add(specular_sum, hn::Mul(lit_colour, pw[k])), specular_sum);
        };
        add(c[k].x, (*specular_sums)[k].x, light.color.x);
        add(c[k].y, (*specular_sums)[k].y, light.color.y);
        add(c[k].z, (*specular_sums)[k].z, light.color.z);
      }
    } else {
      for (int k = 0; k < K; ++k) {
        auto add = [&](V& ck, float colour, V diffuse, V specular) {
          const V term = hn::Mul(hn::Mul(att[k], hn::Set(d, colour)),
                                 hn::Add(hn::Mul(diffuse, ndl[k]), hn::Mul(specular, pw[k])));
          ck = hn::IfThenElse(lit[k], hn::Add(ck, term), ck);
        };
        const V3 kd = mat.diffuse(k), ks = mat.specular(k);
        add(c[k].x, light.color.x, kd.x, ks.x);
        add(c[k].y, light.color.y, kd.y, ks.y);
        add(c[k].z, light.color.z, kd.z, ks.z);
      }
    }
  }
}
