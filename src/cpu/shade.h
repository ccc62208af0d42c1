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

// Shades pixels [x0, x0 + span.count) of row y. Depth is screen-linear in t_v (GL 4.6 core
// spec. 14.6.1, eq. 14.9), clamped to the depth range [0, 1] as llvmpipe does. Where the frame
// records bounds, each written pixel gets `bound_lsb`.
void shade_span(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, const SpanParams& span, const float* tw,
                int x0, int y, float bound_lsb, Image& frame);

}  // namespace pcphong
