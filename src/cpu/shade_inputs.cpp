#include "cpu/shade_inputs.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "core/shader_math.h"
#include "cpu/texture_sample.h"

namespace pcphong {
namespace {

// Varying k of the material inputs at pixel (x, y) from the triangle's plane, as llvmpipe
// interpolates it: plane * (1 / plane_{1/w}) for a smooth varying (lp_bld_interp.c), the plane
// itself for a noperspective one.
template <class T>
T input_at(const SetupTriangleT<T>& t, const TriangleInputsT<T>& in, int k, int x, int y, bool perspective) {
  const T a = in.plane[k].at(x, y);
  return perspective ? a * (T(1) / t.oow.at(x, y)) : a;
}

// The implicit LOD of the 2x2 quad whose top-left pixel is (qx, qy): its texture coordinates at
// TL, TR and BL from the planes, as llvmpipe's helper pixels evaluate them on the current
// triangle's plane whether or not they are covered (MESA-TEXTURES.md, section 2).
template <class T>
QuadLod lod_at(const SetupTriangleT<T>& t, const TriangleInputsT<T>& in, const TextureView& texture,
               const Sampler& sampler, int qx, int qy, bool perspective) {
  QuadCoords q;
  const int xs[3] = {qx, qx + 1, qx}, ys[3] = {qy, qy, qy + 1};
  for (int i = 0; i < 3; ++i) {
    q.s[i] = float(input_at(t, in, 0, xs[i], ys[i], perspective));
    q.t[i] = float(input_at(t, in, 1, xs[i], ys[i], perspective));
  }
  return quad_lod(texture, sampler, q);
}

}  // namespace

template <class T>
void shade_inputs_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                       const InputSpan<T>& in, const T* tw, int x0, int count, int y, float bound_lsb, Image& frame) {
  const MaterialInputs& m = *in.inputs;
  const bool planes = ctx.varyings != VaryingPlanes::None;
  const bool perspective = in.perspective;
  const bool switches = in.texture && m.sampler.min != m.sampler.mag;  // the 4x2 block's other quad matters
  const Vec3<T> dn = b.normal - a.normal, dp = b.position - a.position;
  const bool bounds = !frame.error_bound_lsb.empty();
  float colour_change = 0.0f;  // the largest change of a colour channel along the span
  for (int k = 2; k < kInputVaryings && bounds; ++k) colour_change = std::max(colour_change, float(std::abs(in.b.v[k] - in.a.v[k])));
  float pixel_bound = bound_lsb;
  // The LOD of the quad the last pixel was in: the next pixel of a span is in the same quad every
  // other pixel (quads are two pixels wide).
  int last_qx = INT32_MIN, last_qy = INT32_MIN;
  QuadLod lod, partner;
  auto bound_at = [&](int) { return pixel_bound; };
  shade_pixels(t, x0, count, y, bound_at, frame, [&](int i, int x) -> std::optional<Vec3<T>> {
    Vec3<T> n, p;
    T v[kInputVaryings];
    if (planes) {
      const T w = perspective ? T(1) / t.oow.at(x, y) : T(1);
      for (int k = 0; k < 3; ++k) {
        n[k] = perspective ? t.varying[k].at(x, y) * w : t.varying[k].at(x, y);
        p[k] = perspective ? t.varying[k + 3].at(x, y) * w : t.varying[k + 3].at(x, y);
      }
      for (int k = 0; k < kInputVaryings; ++k) v[k] = input_at(t, *in.triangle, k, x, y, perspective);
    } else {
      const T w = tw[i];
      n = a.normal + w * dn;
      p = a.position + w * dp;
      for (int k = 0; k < kInputVaryings; ++k) v[k] = in.a.v[k] + w * (in.b.v[k] - in.a.v[k]);
    }
    glm::vec4 texel(1.0f), spread(0.0f);
    if (in.texture) {
      const int qx = x & ~1, qy = y & ~1;
      if (qx != last_qx || qy != last_qy) {
        lod = lod_at(t, *in.triangle, *in.texture, m.sampler, qx, qy, perspective);
        partner = switches ? lod_at(t, *in.triangle, *in.texture, m.sampler, qx ^ 2, qy, perspective) : lod;
        last_qx = qx, last_qy = qy;
      }
      texel = sample_texture(*in.texture, m.sampler, true, float(v[0]), float(v[1]), lod, partner);
      if (bounds)
        spread = texel_spread(*in.texture, m.sampler, true, float(v[0]), float(v[1]), in.tw_error * float(in.b.v[0] - in.a.v[0]),
                              in.tw_error * float(in.b.v[1] - in.a.v[1]), lod);
    }
    const glm::vec4 colour{float(v[2]), float(v[3]), float(v[4]), float(v[5])};
    const glm::vec4 base = (m.factor * texel) * colour;  // phong.frag's order
    if (base.a < m.alpha_cutoff) return std::nullopt;    // alphaMode MASK: discarded
    const PhongMaterial material = phong_at(m, glm::vec3(base));
    n = shader_normalize(n);
    if (ctx.flip_normal) n = -n;
    if (bounds) {
      const glm::vec3 gain = glm::vec3(phong_as<T>(phong_at(m, glm::vec3(1.0f)), *ctx.lights, n, p, ctx.orthographic) -
                                       phong_as<T>(phong_at(m, glm::vec3(0.0f)), *ctx.lights, n, p, ctx.orthographic));
      float term = 0.0f;
      for (int c = 0; c < 3; ++c)
        term = std::max(term, std::abs(gain[c]) * m.factor[c] * (colour[c] * spread[c] + texel[c] * in.tw_error * colour_change));
      pixel_bound = std::min(255.0f, bound_lsb + 255.0f * term);
    }
    Vec3<T> c = phong_as<T>(material, *ctx.lights, n, p, ctx.orthographic);
    // A NaN colour (the inputs of a triangle the noperspective clipper made NaN, clip.cpp) is
    // written as the 0 that llvmpipe's NaN becomes in an 8-bit target, so that a float frame
    // stays finite as the ABI asks of every frame.
    for (int k = 0; k < 3; ++k)
      if (std::isnan(c[k])) c[k] = T(0);
    return c;
  });
}

template void shade_inputs_span(const ShadeContext&, const SetupTriangleT<float>&, const SpanEndT<float>&,
                                const SpanEndT<float>&, const InputSpan<float>&, const float*, int, int, int, float, Image&);
template void shade_inputs_span(const ShadeContext&, const SetupTriangleT<double>&, const SpanEndT<double>&,
                                const SpanEndT<double>&, const InputSpan<double>&, const double*, int, int, int, float,
                                Image&);

}  // namespace pcphong
