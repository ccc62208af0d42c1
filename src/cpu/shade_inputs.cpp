#include "cpu/shade_inputs.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <optional>
#include <span>

#include "core/shader_math.h"
#include "cpu/sensitivity.h"
#include "cpu/shade_inputs_batch.h"
#include "cpu/shade_wide.h"
#include "cpu/texture_sample.h"

namespace pcphong {
namespace {

// Planes k of `planes` (for each k in `used`) at pixel (x, y), as llvmpipe interpolates a varying:
// plane * (1 / plane_{1/w}) for a smooth one (lp_bld_interp.c; w = that reciprocal, taken once a
// pixel), the plane itself for a noperspective one; into out[k].
template <class T>
[[gnu::always_inline]] inline void planes_at(const PlaneT<T>* planes, const int* used, int count, int x, int y, T w,
                                             bool perspective, T* out) {
  for (int i = 0; i < count; ++i) out[used[i]] = perspective ? planes[used[i]].at(x, y) * w : planes[used[i]].at(x, y);
}

// The coordinates of the 2x2 quad whose top-left pixel is (qx, qy) (planes s and t at TL, TR and
// BL), as llvmpipe's helper pixels evaluate them on the current triangle's plane whether or not
// they are covered (MESA-TEXTURES.md, section 2), from which its implicit LOD is found.
template <class T>
[[gnu::always_inline]] inline QuadCoords quad_coords(const PlaneT<T>& oow, const PlaneT<T>& s, const PlaneT<T>& t,
                                                     int qx, int qy, bool perspective) {
  QuadCoords q;
  const int xs[3] = {qx, qx + 1, qx}, ys[3] = {qy, qy, qy + 1};
  for (int i = 0; i < 3; ++i) {
    const T w = perspective ? T(1) / oow.at(xs[i], ys[i]) : T(1);
    q.s[i] = float(perspective ? s.at(xs[i], ys[i]) * w : s.at(xs[i], ys[i]));
    q.t[i] = float(perspective ? t.at(xs[i], ys[i]) * w : t.at(xs[i], ys[i]));
  }
  return q;
}

// The float renderer's entry points to the two above, built with FMA and without as
// texture_sample.cpp's are: PlaneT::at's std::fma in the baseline build is a libm call, which was
// most of a planes-drawn textured pixel's own time (perf, gouraud, checker); both round once, so
// both give the same bits.
__attribute__((target_clones("fma", "default"))) void float_planes_at(const PlaneT<float>* planes, const int* used,
                                                                      int count, int x, int y, float w, bool perspective,
                                                                      float* out) {
  planes_at(planes, used, count, x, y, w, perspective, out);
}
__attribute__((target_clones("fma", "default"))) QuadCoords float_quad_coords(const PlaneT<float>& oow, const PlaneT<float>& s,
                                                                              const PlaneT<float>& t, int qx, int qy,
                                                                              bool perspective) {
  return quad_coords(oow, s, t, qx, qy, perspective);
}
template <class T>
void input_planes_at(const PlaneT<T>* planes, const int* used, int count, int x, int y, T w, bool perspective, T* out) {
  if constexpr (std::is_same_v<T, float>) float_planes_at(planes, used, count, x, y, w, perspective, out);
  else planes_at(planes, used, count, x, y, w, perspective, out);
}

template <class T>
QuadLod lod_at(const SetupTriangleT<T>& t, const TriangleInputsT<T>& in, const TextureView& texture,
               const Sampler& sampler, int set, int qx, int qy, bool perspective) {
  const int k = kTexcoordVarying[set];
  if constexpr (std::is_same_v<T, float>)
    return quad_lod(texture, sampler, float_quad_coords(t.oow, in.plane[k], in.plane[k + 1], qx, qy, perspective));
  else
    return quad_lod(texture, sampler, quad_coords(t.oow, in.plane[k], in.plane[k + 1], qx, qy, perspective));
}

// One texture slot's LODs, found once per quad: a span's next pixel is in the same quad every
// other pixel (quads are two pixels wide).
struct SlotLod {
  int qx = INT32_MIN, qy = INT32_MIN;
  QuadLod lod, partner;  // the 4x2 block's other quad, which the min/mag switch looks at
};

// How far a pixel's colour can move when its inputs move by their spreads (docs/textures.md, "The
// bound"). With the diffuse and specular light sums L_d and L_s(s) (per channel, the lighting with
// k_d = 1 or k_s = 1 alone), the lit colour is
//   c = 0.05 base o + e + L_d base (1 - m) + L_s(s) (0.04 (1 - m) + base m),
// affine in base, m, o and e and monotone in s (x^s falls as s grows for x in [0, 1]). Each
// product's change is bounded by |x||dy| + |y||dx| + |dx||dy|, and L_s's by its values at the
// exponents of roughness r -/+ dr. The normal and position are the pixel's own: the lighting's
// part (from t_w) is the span's bound, added to this.
struct InputSpreads {
  glm::vec3 base{0.0f}, emissive{0.0f};
  float metallic = 0, roughness = 0, occlusion = 0;
};

template <class T>
float spread_term(const ShadeContext& ctx, const PhongMaterial& at, const glm::vec3& base, float metallic,
                  float roughness, float occlusion, const InputSpreads& d, const Vec3<T>& n, const Vec3<T>& p) {
  auto light = [&](float kd, float ks, float s) {
    PhongMaterial only;
    only.diffuse = glm::vec3(kd), only.specular = glm::vec3(ks), only.shininess = s;
    return glm::vec3(phong_as<T>(only, *ctx.lights, n, p, ctx.orthographic));
  };
  const glm::vec3 ld = light(1.0f, 0.0f, at.shininess), ls = light(0.0f, 1.0f, at.shininess);
  glm::vec3 ls_max = ls, dls(0.0f);
  if (d.roughness > 0.0f) {
    const glm::vec3 ls_wide = light(0.0f, 1.0f, shininess_of_roughness(std::min(roughness + d.roughness, 1.0f)));
    const glm::vec3 ls_narrow = light(0.0f, 1.0f, shininess_of_roughness(std::max(roughness - d.roughness, 0.0f)));
    ls_max = glm::max(ls_max, ls_wide);
    dls = glm::max(glm::abs(ls_wide - ls), glm::abs(ls - ls_narrow));
  }
  const float dm = d.metallic, o = std::abs(occlusion), dod = d.occlusion;
  float term = 0.0f;
  for (int c = 0; c < 3; ++c) {
    const float b = base[c], db = d.base[c];
    const float ambient = 0.05f * (db * (o + dod) + b * dod) + d.emissive[c];
    const float diffuse = ld[c] * (db * (1.0f - metallic + dm) + b * dm);
    const float specular = ls_max[c] * (0.04f * dm + db * (metallic + dm) + b * dm) + dls[c] * at.specular[c];
    term = std::max(term, std::abs(ambient) + std::abs(diffuse) + std::abs(specular));
  }
  return term;
}

// A pixel's inputs term: each input's value and spread from its texels' (and, for the base colour,
// from the colour's spread dc), then spread_term.
template <class T>
float inputs_term(const ShadeContext& ctx, const MaterialInputs& m, const PhongMaterial& material, const glm::vec4& base,
                  const glm::vec4& colour, const MaterialTexels& texels, const glm::vec4 (&spread)[kTextureSlots], float dc,
                  const Vec3<T>& n, const Vec3<T>& p) {
  InputSpreads d;
  const glm::vec4 texel = texels.at[kBaseColour];
  d.base = glm::vec3(m.factor) * (glm::vec3(colour) * glm::vec3(spread[kBaseColour]) +
                                  (glm::vec3(texel) + glm::vec3(spread[kBaseColour])) * dc);
  const glm::vec4 mr = texels.at[kMetallicRoughness];
  const bool has_mr = m.textures[kMetallicRoughness].image;
  const float metallic = has_mr ? m.metallic * mr.b : m.metallic, roughness = m.roughness * mr.g;
  if (has_mr) d.metallic = m.metallic * spread[kMetallicRoughness].b, d.roughness = m.roughness * spread[kMetallicRoughness].g;
  float occlusion = 1.0f;
  if (m.textures[kOcclusion].image) {
    occlusion = (1.0f - m.occlusion_strength) + texels.at[kOcclusion].r * m.occlusion_strength;
    d.occlusion = std::abs(m.occlusion_strength) * spread[kOcclusion].r;
  }
  d.emissive = glm::abs(m.emissive) * glm::vec3(spread[kEmissive]);
  return spread_term<T>(ctx, material, glm::vec3(base), metallic, roughness, occlusion, d, n, p);
}

// An unlit pixel's inputs term: its colour is the base colour, factor * texel * colour, whose change
// is bounded as inputs_term bounds d.base. The span's bound_lsb, the lighting's part, is kept: an
// over-count for a pixel that is not lit, never an under-count.
inline float unlit_term(const MaterialInputs& m, const glm::vec4& colour, const glm::vec4& texel, const glm::vec4& spread, float dc) {
  const glm::vec3 d = glm::abs(glm::vec3(m.factor)) * (glm::vec3(colour) * glm::vec3(spread) + (glm::vec3(texel) + glm::vec3(spread)) * dc);
  return std::max({d.r, d.g, d.b});
}

// A normal-mapped pixel's term (docs/textures.md, "The bound"): the mapped normal
// n' = normalize(F m), F = (t, b, n), m = normalize(m_raw), turns when t_w moves by its error d.
// Over the span the interpolated normal turns by th_n <= (pi/2) d |N_b - N_a| / min |N| and the
// tangent by th_t likewise (cpu/sensitivity.h's bound for a unit vector), the bitangent
// cross(n, t) w by at most th_n + th_t; m_raw moves by the texel's spread, times 2 and the scale,
// and so m by th_m <= (pi/2) |dm_raw| / |m_raw|. F m then moves by at most
// e = |m_x| th_t + |m_y| (th_n + th_t) + |m_z| th_n + ||F|| th_m, with ||F||^2 at most the largest
// row sum of |F^T F| (Gershgorin: 1 for an orthonormal frame), and n' by th <= (pi/2) e / (|F m| - e).
// The colour moves by at most th times colour_per_normal_radian over that turn (whose specular
// part, s (R.V)^(s-1), is small away from a highlight). The span's own bound already holds the
// view's and the lights' turns. First order, as the span's is; 1 (255 LSB) where e reaches |F m|.
template <class T>
float normal_texture_term(const ShadeContext& ctx, const PhongMaterial& material, const glm::vec3& n, const glm::vec4& tangent,
                          const glm::vec4& texel, const glm::vec4& spread, float scale, const InputSpan<T>& in,
                          const glm::vec3& normal_a, const glm::vec3& normal_b, const glm::vec3& p) {
  constexpr float kHalfPi = 1.5707964f;
  const glm::vec3 ta(float(in.a.v[kTangentVarying]), float(in.a.v[kTangentVarying + 1]), float(in.a.v[kTangentVarying + 2]));
  const glm::vec3 tb(float(in.b.v[kTangentVarying]), float(in.b.v[kTangentVarying + 1]), float(in.b.v[kTangentVarying + 2]));
  auto turn_of = [&](const glm::vec3& va, const glm::vec3& vb) {
    const float shortest = distance_to_segment(glm::vec3(0.0f), va, vb);
    return shortest > 0.0f ? kHalfPi * in.tw_error * glm::length(vb - va) / shortest : 1.0f;
  };
  const float th_n = turn_of(normal_a, normal_b), th_t = turn_of(ta, tb);
  glm::vec3 m = glm::vec3(texel) * 2.0f - 1.0f;
  m.x *= scale, m.y *= scale;
  const float m_len = glm::length(m);
  if (!(m_len > 0.0f)) return 1.0f;
  const float th_m = kHalfPi * glm::length(2.0f * glm::vec3(spread) * glm::vec3(std::abs(scale), std::abs(scale), 1.0f)) / m_len;
  const glm::vec3 mu = m / m_len;
  const glm::vec3 t = glm::normalize(glm::vec3(tangent));
  const glm::vec3 bt = glm::cross(n, t) * tangent.w;
  const float tb_ = std::abs(glm::dot(t, bt)), tn = std::abs(glm::dot(t, n)), bn = std::abs(glm::dot(bt, n));
  const float gram = std::max({glm::dot(t, t) + tb_ + tn, tb_ + glm::dot(bt, bt) + bn, tn + bn + glm::dot(n, n)});
  const float s = glm::length(t * mu.x + bt * mu.y + n * mu.z);
  const float e = std::abs(mu.x) * th_t + std::abs(mu.y) * (th_n + th_t) + std::abs(mu.z) * th_n + std::sqrt(gram) * th_m;
  if (!(e < s)) return 1.0f;
  const float turn = kHalfPi * e / (s - e);
  const glm::vec3 mapped = glm::normalize(t * mu.x + bt * mu.y + n * mu.z);
  const glm::vec3 lit = ctx.flip_normal ? -mapped : mapped;  // the normal the pixel is lit by
  return std::min(1.0f, turn * colour_per_normal_radian(material, *ctx.lights, lit, p, ctx.orthographic, turn));
}

// Slot `slot`'s LODs for the quad of pixel (x, y), found when the quad is not q's.
template <class T>
void quad_at(const SetupTriangleT<T>& t, const InputSpan<T>& in, int slot, int x, int y, SlotLod& q) {
  const int qx = x & ~1, qy = y & ~1;
  if (qx == q.qx && qy == q.qy) return;
  const InputTexture& tex = in.inputs->textures[slot];
  const TextureView& view = in.textures[slot];
  q.lod = lod_at(t, *in.triangle, view, tex.sampler, tex.texcoord, qx, qy, in.perspective);
  const bool switches = tex.sampler.min != tex.sampler.mag;
  q.partner = switches ? lod_at(t, *in.triangle, view, tex.sampler, tex.texcoord, qx ^ 2, qy, in.perspective) : q.lod;
  q.qx = qx, q.qy = qy;
}

// Texture slot `slot` read at the pixel's coordinates v (its quad's LODs found once per quad, in
// `lods`), and with bounds its spread over how far the model's t_w error moves them.
template <class T>
void read_slot(const SetupTriangleT<T>& t, const InputSpan<T>& in, int slot, const T* v, int x, int y, bool bounds,
               SlotLod& q, glm::vec4& texel, glm::vec4& spread) {
  const InputTexture& tex = in.inputs->textures[slot];
  const TextureView& view = in.textures[slot];
  quad_at(t, in, slot, x, y, q);
  const int k = kTexcoordVarying[tex.texcoord];
  const float s = float(v[k]), tt = float(v[k + 1]);
  texel = sample_texture(view, tex.sampler, slot_is_srgb(slot), s, tt, q.lod, q.partner);
  if (bounds)
    spread = texel_spread(view, tex.sampler, slot_is_srgb(slot), s, tt, in.tw_error * float(in.b.v[k] - in.a.v[k]),
                          in.tw_error * float(in.b.v[k + 1] - in.a.v[k + 1]), q.lod);
}

// rate:N's shading points on a span of material inputs: their t_w and light sums, and each
// segment's 1 / (t_w,k1 - t_w,k0) (0 where the two are equal), as shade.cpp's shade_coarse.
template <class T>
struct CoarseLight {
  std::vector<T> tw, inv;
  std::vector<Vec3<T>> diffuse, specular;  // L_d, L_s at each point
};

// On a wide target (`wide`, float), its kernel takes each step (WideCoarseLightSums); for the
// deferred batches (`deferred`), into the kernel's scratch alone (ShadeStaging::coarse), which
// CoarseSums reads, and `out` is left as it was.
template <class T>
void light_points(const ShadeContext& ctx, const SpanEndT<T>& a, const SpanEndT<T>& b, float shininess, const T* tw,
                  int count, CoarseLight<T>& out, ShadeStaging* wide, bool deferred) {
  const int points = coarse_points(count, ctx.rate);
  const bool kernel = std::is_same_v<T, float> && wide && wide->coarse_light_sums;
  if (!(kernel && deferred)) {
    out.tw.resize(std::size_t(points)), out.inv.resize(std::size_t(points));
    out.diffuse.resize(std::size_t(points)), out.specular.resize(std::size_t(points));
  }
  if constexpr (std::is_same_v<T, float>)
    if (kernel) {
      if (deferred) return wide->coarse_light_sums(ctx, a, b, shininess, tw, count, wide->coarse, nullptr, nullptr, nullptr, nullptr);
      return wide->coarse_light_sums(ctx, a, b, shininess, tw, count, wide->coarse, out.tw.data(), out.inv.data(),
                                     out.diffuse.data(), out.specular.data());
    }
  for (std::size_t j = 0; j < std::size_t(points); ++j) {
    const T w = tw[coarse_point(int(j), count, ctx.rate)];
    out.tw[j] = w;
    Vec3<T> n = shader_normalize(a.normal + w * (b.normal - a.normal));
    if (ctx.flip_normal) n = -n;
    const Vec3<T> p = a.position + w * (b.position - a.position);
    const LightSums<T> sums = light_sums_as<T>(*ctx.lights, n, p, ctx.orthographic, shininess);
    out.diffuse[j] = sums.diffuse, out.specular[j] = sums.specular;
  }
  for (std::size_t j = 0; j + 1 < std::size_t(points); ++j) {
    const T dtw = out.tw[j + 1] - out.tw[j];
    out.inv[j] = dtw != T(0) ? T(1) / dtw : T(0);
  }
}

// Pixel i's colour from its coefficients and the light sums interpolated between its segment's
// points (a point takes its own).
template <class T>
Vec3<T> coarse_colour(const CoarseLight<T>& cl, const PhongMaterial& m, int i, int count, int rate, T tw) {
  const std::size_t j = std::size_t(i / rate), last = cl.tw.size() - 1;
  Vec3<T> ld, ls;
  if (i % rate == 0 || i == count - 1) {
    const std::size_t k = i % rate == 0 ? j : last;
    ld = cl.diffuse[k], ls = cl.specular[k];
  } else {
    const T along = (tw - cl.tw[j]) * cl.inv[j];
    ld = cl.diffuse[j] + along * (cl.diffuse[j + 1] - cl.diffuse[j]);
    ls = cl.specular[j] + along * (cl.specular[j + 1] - cl.specular[j]);
  }
  return Vec3<T>(m.ambient) + Vec3<T>(m.diffuse) * ld + Vec3<T>(m.specular) * ls;
}

// A blended pixel's bound (alphaMode BLEND): the result is a c + (1 - a) d, so its error is at
// most a e_c + (1 - a) e_d + |da| |c - d| per channel, e_d the bound the frame holds for what is
// under it (0 where nothing is), da the alpha's spread.
float blended_bound(const Image& frame, std::size_t at, const glm::vec3& c, float alpha, float own, float da) {
  const glm::vec4 dst = frame.format == ColourFormat::Float ? frame.rgba[at] : from_rgba8(frame.rgba8[at]);
  const float a = std::clamp(alpha, 0.0f, 1.0f);
  float apart = 0.0f;
  for (int k = 0; k < 3; ++k) apart = std::max(apart, std::abs(std::min(c[k], 1.0f) - std::min(dst[k], 1.0f)));
  return std::min(255.0f, a * own + (1.0f - a) * frame.error_bound_lsb[at] + 255.0f * da * apart);
}

// How far the base colour's alpha can move: factor_a (colour_a texel spread_a + (texel_a +
// spread_a) colour spread).
float alpha_spread(const MaterialInputs& m, const glm::vec4& colour, const glm::vec4& texel, float texel_spread,
                   float colour_spread) {
  return m.factor.a * (colour.a * texel_spread + (texel.a + texel_spread) * colour_spread);
}

// gouraud's pixel (ShadeContext::lit_vertices): the face's light sums from the vertices (the
// front's in the normal and position planes, the back's in the inputs', vertex_lighting.h), weighed
// by the pixel's coefficients: (k_a + k_d L_d) + k_s L_s, as phong.frag's LIT_VERTICES writes it.
// Its bound is the span's, as an untextured gouraud pixel's; a blended one's that share of it and
// of the bound beneath (blended_bound).
template <class T>
Vec4<T> gouraud_colour(const ShadeContext& ctx, const PhongMaterial& material, const Vec3<T>& front_diffuse,
                       const Vec3<T>& front_specular, const T* v, float alpha, bool blended_bounds, float& pixel_bound,
                       float& texture_part, float bound_lsb, const Image& frame, int x, int y) {
  const Vec3<T> back_diffuse(v[kBackDiffuseVarying], v[kBackDiffuseVarying + 1], v[kBackDiffuseVarying + 2]);
  const Vec3<T> back_specular(v[kBackSpecularVarying], v[kBackSpecularVarying + 1], v[kBackSpecularVarying + 2]);
  const Vec3<T>& ld = ctx.flip_normal ? back_diffuse : front_diffuse;
  const Vec3<T>& ls = ctx.flip_normal ? back_specular : front_specular;
  Vec3<T> c = (Vec3<T>(material.ambient) + Vec3<T>(material.diffuse) * ld) + Vec3<T>(material.specular) * ls;
  for (int k = 0; k < 3; ++k)
    if (std::isnan(c[k])) c[k] = T(0);  // as shade_inputs_span writes a NaN
  pixel_bound = bound_lsb, texture_part = 0.0f;
  if (blended_bounds) pixel_bound = blended_bound(frame, frame.index(x, y), glm::vec3(c), alpha, bound_lsb, 0.0f);
  return Vec4<T>(c, T(alpha));
}

// A lit pixel staged for the wide lighting: its unit normal (mapped and faced), position and
// coefficients.
[[gnu::always_inline]] inline void stage_lit(MaterialPixels& px, std::size_t j, int pixel, const Vec3<float>& n,
                                             const Vec3<float>& p, const PhongMaterial& material) {
  for (int k = 0; k < 3; ++k) {
    px.normal[k][j] = n[k], px.position[k][j] = p[k];
    px.ambient[k][j] = material.ambient[k], px.diffuse[k][j] = material.diffuse[k];
    px.specular[k][j] = material.specular[k];
  }
  px.shininess[j] = material.shininess;
  px.pixel[j] = pixel;
}

}  // namespace

UsedVaryings used_varyings(const ShadeContext& ctx, const MaterialInputs& m, const TextureView* textures,
                           bool colour_is_one) {
  bool wanted[kInputVaryings] = {};
  for (int slot = 0; slot < kTextureSlots; ++slot)
    if (!textures[slot].levels.empty())
      wanted[kTexcoordVarying[m.textures[slot].texcoord]] = wanted[kTexcoordVarying[m.textures[slot].texcoord] + 1] = true;
  const bool colour = !colour_is_one;
  for (int k = kColourVarying; k < kColourVarying + 4; ++k) wanted[k] = colour;
  if (ctx.lit_vertices)
    for (int k = kBackDiffuseVarying; k < kBackSpecularVarying + 3; ++k) wanted[k] = true;
  else if (!textures[kNormal].levels.empty())
    for (int k = kTangentVarying; k < kTangentVarying + 4; ++k) wanted[k] = true;
  UsedVaryings used;
  for (int k = 0; k < kInputVaryings; ++k)
    if (wanted[k]) used.k[used.count++] = k;
  used.colour = colour;
  return used;
}

const UsedVaryings& every_varying() {
  static const UsedVaryings all = [] {
    UsedVaryings u;
    for (int k = 0; k < kInputVaryings; ++k) u.k[u.count++] = k;
    return u;
  }();
  return all;
}

template <class T>
void shade_inputs_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                       const InputSpan<T>& in, const T* tw, int x0, int count, int y, float bound_lsb, Image& frame) {
  const MaterialInputs& m = *in.inputs;
  const bool planes = ctx.varyings != VaryingPlanes::None;
  const bool perspective = in.perspective;
  const Vec3<T> dn = b.normal - a.normal, dp = b.position - a.position;
  const bool bounds = !frame.error_bound_lsb.empty();
  bool read[kTextureSlots];
  for (int slot = 0; slot < kTextureSlots; ++slot) read[slot] = !in.textures[slot].levels.empty();
  const int* used = in.used->k;  // the varyings a pixel reads, the only ones interpolated
  const int used_count = in.used->count;
  float colour_change = 0.0f;  // the largest change of a colour channel along the span
  for (int k = kColourVarying; k < kInputVaryings && bounds; ++k)
    colour_change = std::max(colour_change, float(std::abs(in.b.v[k] - in.a.v[k])));
  // Coarse lighting needs one normal along the segment: a normal texture turns it per pixel.
  const bool coarse = !planes && ctx.rate > 1 && count >= kCoarseFrom && !read[kMetallicRoughness] && !read[kNormal] && !m.unlit;
  // Without bounds, where every pixel is lit by itself, the span is shaded a stage at a time, its
  // reads and lighting a vector of pixels at a time, with the triangle's other spans (stage_deferred).
  bool deferred = false;
  if constexpr (std::is_same_v<T, float>) deferred = draws_deferred(in, frame);
  thread_local CoarseLight<T> points;
  if (coarse) {  // the deferred batches take the points from the wide kernel's scratch
    light_points(ctx, a, b, m.shininess, tw, count, points, in.wide, deferred);
    if constexpr (std::is_same_v<T, float>)
      if (bounds) {
        ShadeContext widest = ctx;
        widest.material = in.largest;
        bound_lsb = std::min(255.0f, bound_lsb + coarse_shading_bound(widest, a, b, points.tw.data(), int(points.tw.size()), true));
      }
  }
  if constexpr (std::is_same_v<T, float>)
    if (deferred) {  // rate:N's too, its points' sums staged
      if (!coarse) return stage_deferred(ctx, t, a, b, in, read, used, used_count, tw, x0, count, y, frame);
      const CoarseSums sums = coarse_sums(in.wide->coarse, coarse_points(count, ctx.rate), ctx.rate);
      return stage_deferred(ctx, t, a, b, in, read, used, used_count, tw, x0, count, y, frame, &sums);
    }
  // Lit pixels staged for the wide lighting (MaterialPixels): float, lit at every pixel, not
  // blended (a blend reads the colour it lands on before the next pixel is lit); with the wide
  // path above, that is a span drawn with bounds.
  MaterialPixels* staged = nullptr;
  if constexpr (std::is_same_v<T, float>)
    if (in.wide && in.wide->light_material && !coarse && !m.blend && !m.unlit && !ctx.lit_vertices) {
      staged = &in.wide->material_pixels;
      staged->reserve(std::size_t(count));
      staged->count = 0;
    }
  float pixel_bound = bound_lsb;
  SlotLod lods[kTextureSlots];
  // The part of it the inputs' reads add (Image::texture_bound_lsb): all but the lighting's, which
  // is the span's bound (for a blended pixel, that share of it and of the bound beneath).
  float texture_part = 0.0f;
  auto bound_at = [&](int) { return pixel_bound; };
  auto texture_at = [&](int) { return texture_part; };
  shade_pixels(t, x0, count, y, bound_at, frame, [&](int i, int x) -> std::optional<Vec4<T>> {
    Vec3<T> n, p;
    T v[kInputVaryings] = {};
    if (!in.used->colour) v[kColourVarying] = v[kColourVarying + 1] = v[kColourVarying + 2] = v[kColourVarying + 3] = T(1);
    if (planes) {
      const T w = perspective ? T(1) / t.oow.at(x, y) : T(1);
      static constexpr int kSix[6] = {0, 1, 2, 3, 4, 5};
      T np[6];
      input_planes_at(t.varying, kSix, 6, x, y, w, perspective, np);
      n = Vec3<T>(np[0], np[1], np[2]), p = Vec3<T>(np[3], np[4], np[5]);
      input_planes_at(in.triangle->plane, used, used_count, x, y, w, perspective, v);
    } else {
      const T w = tw[i];
      n = a.normal + w * dn;
      p = a.position + w * dp;
      for (const int k : std::span(used, std::size_t(used_count))) v[k] = in.a.v[k] + w * (in.b.v[k] - in.a.v[k]);
    }
    MaterialTexels texels;
    glm::vec4 spread[kTextureSlots] = {};
    for (int slot = 0; slot < kTextureSlots; ++slot)
      if (read[slot]) read_slot(t, in, slot, v, x, y, bounds, lods[slot], texels.at[slot], spread[slot]);
    const glm::vec4 colour{float(v[kColourVarying]), float(v[kColourVarying + 1]), float(v[kColourVarying + 2]),
                           float(v[kColourVarying + 3])};
    const glm::vec4 texel = texels.at[kBaseColour];
    const glm::vec4 base = (m.factor * texel) * colour;  // phong.frag's order
    if (base.a < m.alpha_cutoff) return std::nullopt;    // alphaMode MASK: discarded
    if (m.unlit) {  // points and lines without normals: the base colour (phong.frag, u_unlit)
      if (bounds) {
        pixel_bound = std::min(255.0f, bound_lsb + 255.0f * unlit_term(m, colour, texel, spread[kBaseColour], in.tw_error * colour_change));
        texture_part = std::max(0.0f, pixel_bound - bound_lsb);
      }
      return Vec4<T>(T(base.r), T(base.g), T(base.b), T(base.a));
    }
    const PhongMaterial material = phong_at(m, glm::vec3(base), texels);
    if (ctx.lit_vertices) return gouraud_colour(ctx, material, n, p, v, base.a, m.blend && bounds, pixel_bound, texture_part, bound_lsb, frame, x, y);
    // The pixel's own normal lights it, and with bounds its inputs' term; a coarse pixel without
    // bounds takes its light sums from the shading points instead.
    float turn_term = 0.0f;  // with bounds and a normal texture: how far the mapped normal can turn
    if (!coarse || bounds) {
      n = shader_normalize(n);
      if (read[kNormal]) {
        const Vec4<T> tangent(v[kTangentVarying], v[kTangentVarying + 1], v[kTangentVarying + 2], v[kTangentVarying + 3]);
        if (bounds)
          turn_term = normal_texture_term(ctx, material, glm::vec3(n), glm::vec4(tangent), texels.at[kNormal], spread[kNormal],
                                          m.normal_scale, in, glm::vec3(a.normal), glm::vec3(b.normal), glm::vec3(p));
        n = normal_mapped(n, tangent, texels.at[kNormal], m.normal_scale);
      }
      if (ctx.flip_normal) n = -n;
    }
    if (bounds) {
      const float dc = in.tw_error * colour_change;
      pixel_bound = std::min(255.0f, bound_lsb + 255.0f * (inputs_term<T>(ctx, m, material, base, colour, texels, spread, dc, n, p) + turn_term));
    }
    if constexpr (std::is_same_v<T, float>)
      if (staged) {  // lit after the span, its colour written over the one returned here
        stage_lit(*staged, std::size_t(staged->count++), int(frame.index(x, y)), n, p, material);
        if (bounds) texture_part = std::max(0.0f, pixel_bound - bound_lsb);
        return Vec4<T>(T(0), T(0), T(0), T(base.a));
      }
    Vec3<T> c = coarse ? coarse_colour(points, material, i, count, ctx.rate, tw[i])
                       : phong_as<T>(material, *ctx.lights, n, p, ctx.orthographic);
    // A NaN colour (the inputs of a triangle the noperspective clipper made NaN, clip.cpp) is
    // written as the 0 that llvmpipe's NaN becomes in an 8-bit target, so that a float frame
    // stays finite as the ABI asks of every frame.
    for (int k = 0; k < 3; ++k)
      if (std::isnan(c[k])) c[k] = T(0);
    float lighting_part = bound_lsb;
    if (m.blend && bounds) {
      const std::size_t at = frame.index(x, y);
      const float a = std::clamp(base.a, 0.0f, 1.0f);
      const float beneath = frame.texture_bound_lsb.empty() ? 0.0f : frame.texture_bound_lsb[at];
      lighting_part = a * bound_lsb + (1.0f - a) * (frame.error_bound_lsb[at] - beneath);
      pixel_bound = blended_bound(frame, at, glm::vec3(c), base.a, pixel_bound,
                                  alpha_spread(m, colour, texel, spread[kBaseColour].a, in.tw_error * colour_change));
    }
    if (bounds) texture_part = std::max(0.0f, pixel_bound - lighting_part);
    return Vec4<T>(c, T(base.a));
  }, m.blend, texture_at);
  if (staged && staged->count > 0) write_staged(ctx, *in.wide, frame);
}

template void shade_inputs_span(const ShadeContext&, const SetupTriangleT<float>&, const SpanEndT<float>&,
                                const SpanEndT<float>&, const InputSpan<float>&, const float*, int, int, int, float, Image&);
template void shade_inputs_span(const ShadeContext&, const SetupTriangleT<double>&, const SpanEndT<double>&,
                                const SpanEndT<double>&, const InputSpan<double>&, const double*, int, int, int, float,
                                Image&);

}  // namespace pcphong
