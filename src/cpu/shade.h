// Stage 6, shade: one span's pixels, given its ends and the t_w the model chose. It knows nothing
// of models: attributes from t_w, normalize, Phong (core/lighting.h), depth test LESS, write.
#pragma once
#include <vector>

#include "core/image.h"
#include "core/lighting.h"
#include "cpu/raster.h"

namespace pcphong {

struct ShadeContext {
  const PhongMaterial* material = nullptr;
  const std::vector<EyeLight>* lights = nullptr;
  bool orthographic = false;
  bool flip_normal = false;  // back face of a double-sided material (glTF 2.0 spec. 3.9.2)
};

// Pixel i of a span has t_v = (offset0 + i) * inv_length (tw_model.h).
template <class T>
struct SpanPixels {
  T offset0 = 0, inv_length = 0;
  int count = 0;
  T tv(int i) const { return (offset0 + T(i)) * inv_length; }
};

// Shades pixels [x0, x0 + count) of row y. Depth is screen-linear in t_v (GL 4.6 core spec.
// 14.6.1, eq. 14.9), clamped to the depth range [0, 1] as llvmpipe does. Where the frame records
// bounds, each written pixel gets `bound_lsb`. The frame stores float whatever T is.
template <class T>
void shade_span(const ShadeContext& ctx, const SpanEndT<T>& a, const SpanEndT<T>& b, const SpanPixels<T>& span,
                const T* tw, int x0, int y, float bound_lsb, Image& frame);

// The float renderer's call: the span as the model saw it.
inline void shade_span(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, const SpanParams& s, const float* tw,
                       int x0, int y, float bound_lsb, Image& frame) {
  shade_span<float>(ctx, a, b, SpanPixels<float>{s.offset0, s.inv_length, s.count}, tw, x0, y, bound_lsb, frame);
}

}  // namespace pcphong
