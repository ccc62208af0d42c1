#include "cpu/shade.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

template <class T>
void shade_span(const ShadeContext& ctx, const SpanEndT<T>& a, const SpanEndT<T>& b, const SpanPixels<T>& span,
                const T* tw, int x0, int y, float bound_lsb, Image& frame) {
  const bool bounds = !frame.error_bound_lsb.empty();
  const Vec3<T> dn = b.normal - a.normal, dp = b.position - a.position;
  const T dz = b.z - a.z;
  const std::size_t row = frame.index(0, y);
  for (int i = 0; i < span.count; ++i) {
    const std::size_t at = row + std::size_t(x0 + i);
    const float z = float(std::clamp(a.z + span.tv(i) * dz, T(0), T(1)));
    if (!(z < frame.depth[at])) continue;
    Vec3<T> n = a.normal + tw[i] * dn;
    n = n * (T(1) / std::sqrt(glm::dot(n, n)));  // GLSL normalize
    if (ctx.flip_normal) n = -n;
    const Vec3<T> p = a.position + tw[i] * dp;
    const Vec3<T> c = phong_as<T>(*ctx.material, *ctx.lights, n, p, ctx.orthographic);
    frame.rgba[at] = glm::vec4(glm::vec3(c), 1.0f);
    frame.depth[at] = z;
    frame.covered[at] = 1;
    if (bounds) frame.error_bound_lsb[at] = bound_lsb;
  }
}

template void shade_span(const ShadeContext&, const SpanEndT<float>&, const SpanEndT<float>&, const SpanPixels<float>&,
                         const float*, int, int, float, Image&);
template void shade_span(const ShadeContext&, const SpanEndT<double>&, const SpanEndT<double>&,
                         const SpanPixels<double>&, const double*, int, int, float, Image&);

}  // namespace pcphong
