// Stage 6, shade: one span's pixels, given its ends and the t_w the model chose (or, for the exact
// and screen-linear t_w, computed here per pixel: InlineTw): varyings from t_w (or from the
// triangle's planes), normalize, Phong (core/lighting.h), depth test LESS, write.
#pragma once
#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "core/image.h"
#include "core/lighting.h"
#include "cpu/raster.h"

namespace pcphong {

struct ShadeStaging;  // shade_wide.h

struct ShadeContext {
  const PhongMaterial* material = nullptr;
  const std::vector<EyeLight>* lights = nullptr;
  bool orthographic = false;
  bool flip_normal = false;  // back face of a double-sided material (glTF 2.0 spec. 3.9.2)
  VaryingPlanes varyings = VaryingPlanes::None;  // None: from t_w along the span
  // Not None: t_w is not read from the span's array but computed per pixel, as the model's fill()
  // would write it (float only): a vector of pixels at a time in the wide kernel, without the
  // array's store and load (1/Z at the ends is the ends' oow).
  InlineTw inline_tw = InlineTw::None;
  // The drawing thread's staging for the wide kernel (shade_wide.h); null runs the scalar code.
  ShadeStaging* staging = nullptr;
  // gouraud (vertex_lighting.h): the varyings are the front and back faces' lit colours; the
  // pixel takes its face's, unlit.
  bool lit_vertices = false;
  // rate:N (N > 1): on a span of at least kCoarseFrom pixels, the lighting at its shading points only,
  // pixels coarse_point(j) (every N-th and the last), and between two of them the lit colour
  // interpolated in t_w (models/rate.cpp).
  int rate = 1;
  // adaptive:TOL (float only): the span's shading error within this many LSB (its t_w is exact,
  // whose rounding is recorded on top): on a span of at least kCoarseFrom pixels, the lighting at the points
  // plan_shading chooses (shading_plan.h), the lit colour interpolated in t_w between them as
  // rate:N interpolates it; 0: every pixel lit.
  float chord_tolerance = 0.0f;
};

// rate:N shades spans of at least this many pixels coarsely; shorter ones are lit at every pixel.
// Coarse shading lights a span's points a vector at a time, alone, where per-pixel lighting packs
// short spans' pixels into full vectors lit four at a time (shade_wide.h, ShadeStaging): below
// this length the coarse span cost more than it saved. rate:4, one thread, 1080p, AVX-512, this
// Zen 5, 2026-12-23, ms against exact's: from 3 pixels spheres 11.80 (8.05), Suzanne 3.36 (2.71);
// from 16: 8.08, 2.58; from 32: 7.74 (8.02), 2.51 (2.76); from 64: 7.68, 2.54; corridor 4.6-4.8
// (9.0-9.3) at every length.
constexpr int kCoarseFrom = 32;

// The shading points of a span of `count` pixels at rate N: pixels min(j N, count - 1) for
// j = 0 .. coarse_points - 1.
inline int coarse_points(int count, int rate) { return (count - 1 + rate - 1) / rate + 1; }
inline int coarse_point(int j, int count, int rate) { return j * rate < count - 1 ? j * rate : count - 1; }

// The per-pixel loop, with the colour's source chosen once per span (`colour_at(i, x)`): depth
// test LESS against the triangle's depth plane, then colour, depth, bound and id written.
template <class>
constexpr bool is_optional = false;
template <class U>
constexpr bool is_optional<std::optional<U>> = true;

// alphaMode BLEND's write (GL 4.6 core spec. 17.3.6.1; SRC_ALPHA, ONE_MINUS_SRC_ALPHA for colour,
// ONE, ONE_MINUS_SRC_ALPHA for alpha) as llvmpipe blends a float target: src a + dst (1 - a) and
// src + dst (1 - a), each step rounded, no fusing. Its lerp shortcut for complementary factors,
// fma(a, src - dst, dst), is not taken when alpha's factors differ from colour's (lp_build_blend,
// not_alpha_dependent); measured: alpha-blend's every pixel equal in this form, 31,598 of them 1
// ulp apart as a lerp. An 8-bit frame is blended in float from its stored value (llvmpipe's 8-bit
// fixed-point blend is not modelled).
glm::vec4 blend_over(const glm::vec4& dst, const glm::vec3& colour, float alpha);

// `bound_lsb` is the span's bound, or a callable giving pixel i's, asked after its colour, and
// `texture_lsb` the part of it the material inputs' reads add (Image::texture_bound_lsb; 0 unless
// given). A `colour_at` that returns std::optional may discard the pixel (GLSL discard): nothing of
// it is written, depth included; one that returns a vec4 under `blend` is blended over the frame
// with its alpha (blend_over).
inline float no_texture_part(int) { return 0.0f; }
// The depth plane at pixels [x0, x0 + count) of row y, clamped to [0, 1] (shade_pixels' depth), into
// `out`. Built with FMA and without (target_clones): PlaneT::at's std::fma is a libm call in the
// baseline build, two of them a pixel on the scalar path (perf, checker); both round once.
void depth_row(const PlaneT<float>& z, int x0, int count, int y, float* out);
template <class T, class Colour, class Bound = float, class TexturePart = float (*)(int)>
void shade_pixels(const SetupTriangleT<T>& t, int x0, int count, int y, Bound bound_lsb, Image& frame, Colour colour_at,
                  bool blend = false, TexturePart texture_lsb = no_texture_part) {
  const bool bounds = !frame.error_bound_lsb.empty(), ids = !frame.primitive.empty();
  const std::size_t row = frame.index(0, y);
  thread_local std::vector<float> depths;
  if constexpr (std::is_same_v<T, float>) {
    if (depths.size() < std::size_t(count)) depths.resize(std::size_t(count));
    depth_row(t.z, x0, count, y, depths.data());
  }
  for (int i = 0; i < count; ++i) {
    const int x = x0 + i;
    const std::size_t at = row + std::size_t(x);
    float z;
    if constexpr (std::is_same_v<T, float>) z = depths[std::size_t(i)];
    else z = float(std::clamp(t.z.at(x, y), T(0), T(1)));
    if (!(z < frame.depth[at])) continue;
    glm::vec4 colour;
    if constexpr (is_optional<decltype(colour_at(i, x))>) {
      const auto lit = colour_at(i, x);
      if (!lit) continue;
      colour = glm::vec4(glm::vec3(*lit), 1.0f);
      if constexpr (std::is_same_v<std::decay_t<decltype(*lit)>, Vec4<T>>)
        if (blend) {
          const glm::vec4 dst = frame.format == ColourFormat::Float ? frame.rgba[at] : from_rgba8(frame.rgba8[at]);
          colour = blend_over(dst, glm::vec3(*lit), float((*lit).w));
        }
    } else {
      colour = glm::vec4(glm::vec3(colour_at(i, x)), 1.0f);
    }
    if (frame.format == ColourFormat::Float) frame.rgba[at] = colour;
    else frame.rgba8[at] = to_rgba8(colour);  // as an RGBA8 target converts it (image.h)
    frame.depth[at] = z;  // coverage is the alpha just written (Image::covered)
    if (bounds) {
      if constexpr (std::is_invocable_v<Bound, int>) frame.error_bound_lsb[at] = bound_lsb(i);
      else frame.error_bound_lsb[at] = bound_lsb;
      if (!frame.texture_bound_lsb.empty()) frame.texture_bound_lsb[at] = texture_lsb(i);
    }
    if (ids) frame.primitive[at] = {t.primitive, std::uint32_t(t.instance)};
  }
}

// Pixel i of a span has t_v = (offset0 + i) * inv_length (tw_model.h).
template <class T>
struct SpanPixels {
  T offset0 = 0, inv_length = 0;
  int count = 0;
  // With InlineTw::Polynomial: the span's polynomial, or null where the model wrote the t_w array.
  const SpanPolynomial* poly = nullptr;
  T tv(int i) const { return (offset0 + T(i)) * inv_length; }
};

// Pixel i's t_w: the array's, or the formula ctx.inline_tw names (tw_model.h).
template <class T>
T span_tw(const ShadeContext& ctx, const SpanPixels<T>& span, const SpanEndT<T>& a, const SpanEndT<T>& b, const T* tw,
          int i) {
  if constexpr (std::is_same_v<T, float>) {
    if (ctx.inline_tw == InlineTw::Exact) return exact_tw(span.tv(i), a.oow, b.oow);
    if (ctx.inline_tw == InlineTw::Linear) return span.tv(i);
    if (ctx.inline_tw == InlineTw::Polynomial && span.poly) return span_polynomial_tw(*span.poly, i);
  }
  return tw[i];
}

// Shades pixels [x0, x0 + count) of row y of triangle t. Depth is the triangle's depth plane
// evaluated per pixel as llvmpipe evaluates it (setup.h, PlaneT; GL 4.6 core spec. 14.6.1,
// eq. 14.9 is screen-linear depth), clamped to the depth range [0, 1]; so every model draws the
// same depth and wins the same depth ties as Mesa. Where the frame records bounds, each written
// pixel gets `bound_lsb`; where it records primitives, the triangle's id. The frame stores float
// whatever T is.
template <class T>
void shade_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                const SpanPixels<T>& span, const T* tw, int x0, int y, float bound_lsb, Image& frame);

// rate:N's shading bound for a span whose `points` shading points have t_w point_tw[0..points):
// the largest chord bound (chord_bound.h) of its segments, each taken as a window whole, the
// points lit again with their lights' terms (only where the frame records bounds). The scalar
// code and the wide kernel both record it, so both record the same.
// `varying`: the coefficients vary per pixel (material inputs) and ctx's material holds their
// largest values; no channel is then taken as saturated (chord_bound.h, eq. B10).
float coarse_shading_bound(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, const float* point_tw, int points,
                           bool varying = false);

// After the last span of a band of rows (float): pixels the wide kernel held back in `staging` to
// fill a vector are lit and written (shade_wide.h).
void shade_flush(ShadeStaging& staging, Image& frame);

// The float renderer's call: the span as the model saw it (and its polynomial, if the shade stage
// evaluates it).
inline void shade_span(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                       const SpanParams& s, const SpanPolynomial* poly, const float* tw, int x0, int y, float bound_lsb,
                       Image& frame) {
  shade_span<float>(ctx, t, a, b, SpanPixels<float>{s.offset0, s.inv_length, s.count, poly}, tw, x0, y, bound_lsb, frame);
}

}  // namespace pcphong
