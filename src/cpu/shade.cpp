#include "cpu/shade.h"

#include <algorithm>
#include <cmath>

#include "core/shader_math.h"
#include "cpu/shade_wide.h"

namespace pcphong {
namespace {

// The per-pixel loop, with the varyings' source chosen once per span (`varyings(i, x, n, p)`).
template <class T, class Varyings>
void shade_pixels(const ShadeContext& ctx, const SetupTriangleT<T>& t, int x0, int count, int y, float bound_lsb,
                  Image& frame, Varyings varyings) {
  const bool bounds = !frame.error_bound_lsb.empty(), ids = !frame.primitive.empty();
  const std::size_t row = frame.index(0, y);
  for (int i = 0; i < count; ++i) {
    const int x = x0 + i;
    const std::size_t at = row + std::size_t(x);
    const float z = float(std::clamp(t.z.at(x, y), T(0), T(1)));
    if (!(z < frame.depth[at])) continue;
    Vec3<T> n, p;
    varyings(i, x, n, p);
    n = shader_normalize(n);
    if (ctx.flip_normal) n = -n;
    const Vec3<T> c = phong_as<T>(*ctx.material, *ctx.lights, n, p, ctx.orthographic);
    const glm::vec4 colour(glm::vec3(c), 1.0f);
    if (frame.format == ColourFormat::Float) frame.rgba[at] = colour;
    else frame.rgba8[at] = to_rgba8(colour);  // as an RGBA8 target converts it (image.h)
    frame.depth[at] = z;  // coverage is the alpha just written (Image::covered)
    if (bounds) frame.error_bound_lsb[at] = bound_lsb;
    if (ids) frame.primitive[at] = {t.primitive, std::uint32_t(t.instance)};
  }
}

}  // namespace

template <class T>
void shade_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                const SpanPixels<T>& span, const T* tw, int x0, int y, float bound_lsb, Image& frame) {
  if constexpr (std::is_same_v<T, float>)  // the same computation, a vector of pixels at a time
    if (ctx.staging && ctx.staging->kernel) return ctx.staging->kernel(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
  const PlaneT<T>* planes = t.varying;
  switch (ctx.varyings) {
    case VaryingPlanes::None: {
      const Vec3<T> dn = b.normal - a.normal, dp = b.position - a.position;
      shade_pixels(ctx, t, x0, span.count, y, bound_lsb, frame, [&](int i, int, Vec3<T>& n, Vec3<T>& p) {
        const T w = span_tw(ctx, span, a, b, tw, i);
        n = a.normal + w * dn;
        p = a.position + w * dp;
      });
      break;
    }
    case VaryingPlanes::Perspective:  // a = plane_{a/w} * (1 / plane_{1/w}), lp_bld_interp.c
      shade_pixels(ctx, t, x0, span.count, y, bound_lsb, frame, [&](int, int x, Vec3<T>& n, Vec3<T>& p) {
        const T w = T(1) / t.oow.at(x, y);
        for (int k = 0; k < 3; ++k) {
          n[k] = planes[k].at(x, y) * w;
          p[k] = planes[k + 3].at(x, y) * w;
        }
      });
      break;
    case VaryingPlanes::Linear:
      shade_pixels(ctx, t, x0, span.count, y, bound_lsb, frame, [&](int, int x, Vec3<T>& n, Vec3<T>& p) {
        for (int k = 0; k < 3; ++k) {
          n[k] = planes[k].at(x, y);
          p[k] = planes[k + 3].at(x, y);
        }
      });
      break;
  }
}

void shade_flush(ShadeStaging& staging, Image& frame) {
  if (staging.kernel) shade_flush_wide(staging, frame);
}

template void shade_span(const ShadeContext&, const SetupTriangleT<float>&, const SpanEndT<float>&,
                         const SpanEndT<float>&, const SpanPixels<float>&, const float*, int, int, float, Image&);
template void shade_span(const ShadeContext&, const SetupTriangleT<double>&, const SpanEndT<double>&,
                         const SpanEndT<double>&, const SpanPixels<double>&, const double*, int, int, float, Image&);

}  // namespace pcphong
