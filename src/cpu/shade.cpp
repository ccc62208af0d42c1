#include "cpu/shade.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

void shade_span(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, const SpanParams& span, const float* tw,
                int x0, int y, float bound_lsb, Image& frame) {
  const bool bounds = !frame.error_bound_lsb.empty();
  const glm::vec3 dn = b.normal - a.normal, dp = b.position - a.position;
  const float dz = b.z - a.z;
  const std::size_t row = frame.index(0, y);
  for (int i = 0; i < span.count; ++i) {
    const std::size_t at = row + std::size_t(x0 + i);
    const float z = std::clamp(a.z + span_tv(span, i) * dz, 0.0f, 1.0f);
    if (!(z < frame.depth[at])) continue;
    glm::vec3 n = a.normal + tw[i] * dn;
    n = n * (1.0f / std::sqrt(glm::dot(n, n)));  // GLSL normalize
    if (ctx.flip_normal) n = -n;
    const glm::vec3 p = a.position + tw[i] * dp;
    const glm::vec3 c = phong(*ctx.material, *ctx.lights, n, p, ctx.orthographic);
    frame.rgba[at] = glm::vec4(c, 1.0f);
    frame.depth[at] = z;
    frame.covered[at] = 1;
    if (bounds) frame.error_bound_lsb[at] = bound_lsb;
  }
}

}  // namespace pcphong
