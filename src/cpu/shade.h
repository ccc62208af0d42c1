// Stage 6, shade: one span's pixels, given its ends and the t_w the model chose (or, for the exact
// and screen-linear t_w, computed here per pixel: InlineTw): varyings from t_w (or from the
// triangle's planes), normalize, Phong (core/lighting.h), depth test LESS, write.
#pragma once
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
};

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
