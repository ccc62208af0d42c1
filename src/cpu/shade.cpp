#include "cpu/shade.h"

#include <algorithm>
#include <cmath>

#include "core/shader_math.h"
#include "cpu/shade_wide.h"

namespace pcphong {
namespace {

// The pixel's colour from its varyings: normalize, face, Phong (core/lighting.h); for gouraud the
// varyings are the lit colours of the two faces (ShadeContext::lit_vertices).
template <class T>
Vec3<T> lit(const ShadeContext& ctx, Vec3<T> n, const Vec3<T>& p) {
  if (ctx.lit_vertices) return ctx.flip_normal ? p : n;
  n = shader_normalize(n);
  if (ctx.flip_normal) n = -n;
  return phong_as<T>(*ctx.material, *ctx.lights, n, p, ctx.orthographic);
}

// The per-pixel loop, with the colour's source chosen once per span (`colour(i, x)`).
template <class T, class Colour>
void shade_pixels(const SetupTriangleT<T>& t, int x0, int count, int y, float bound_lsb, Image& frame, Colour colour_at) {
  const bool bounds = !frame.error_bound_lsb.empty(), ids = !frame.primitive.empty();
  const std::size_t row = frame.index(0, y);
  for (int i = 0; i < count; ++i) {
    const int x = x0 + i;
    const std::size_t at = row + std::size_t(x);
    const float z = float(std::clamp(t.z.at(x, y), T(0), T(1)));
    if (!(z < frame.depth[at])) continue;
    const glm::vec4 colour(glm::vec3(colour_at(i, x)), 1.0f);
    if (frame.format == ColourFormat::Float) frame.rgba[at] = colour;
    else frame.rgba8[at] = to_rgba8(colour);  // as an RGBA8 target converts it (image.h)
    frame.depth[at] = z;  // coverage is the alpha just written (Image::covered)
    if (bounds) frame.error_bound_lsb[at] = bound_lsb;
    if (ids) frame.primitive[at] = {t.primitive, std::uint32_t(t.instance)};
  }
}

// rate:N on a span of at least kCoarseFrom pixels (models/rate.cpp): the shading points
// (coarse_point) lit along the span as every pixel is, then each pixel's colour interpolated in
// t_w between its segment's two points, c_k0 + s (c_k1 - c_k0) with s = (t_w - t_w,k0) *
// inv_k0, inv = 1 / (t_w,k1 - t_w,k0) once a segment (0 where the two are equal); a point
// takes its own colour. `colour_at(w)` lights the span at t_w = w; `tw_at(i)` is pixel i's t_w.
template <class T, class LitAt, class TwAt>
void shade_coarse(const ShadeContext& ctx, const SetupTriangleT<T>& t, int x0, int count, int y, float bound_lsb,
                  Image& frame, LitAt colour_at, TwAt tw_at) {
  struct Points {
    std::vector<T> tw, inv;
    std::vector<Vec3<T>> colour;
  };
  thread_local Points s;
  const int rate = ctx.rate, points = coarse_points(count, rate);
  s.tw.resize(std::size_t(points));
  s.inv.resize(std::size_t(points));
  s.colour.resize(std::size_t(points));
  for (std::size_t j = 0; j < std::size_t(points); ++j) {
    s.tw[j] = tw_at(coarse_point(int(j), count, rate));
    s.colour[j] = colour_at(s.tw[j]);
  }
  for (std::size_t j = 0; j + 1 < std::size_t(points); ++j) {
    const T dtw = s.tw[j + 1] - s.tw[j];
    s.inv[j] = dtw != T(0) ? T(1) / dtw : T(0);
  }
  shade_pixels(t, x0, count, y, bound_lsb, frame, [&](int i, int) {
    const std::size_t j = std::size_t(i / rate);
    if (i % rate == 0) return s.colour[j];                                  // a shading point
    if (i == count - 1) return s.colour[std::size_t(points - 1)];           // the last one
    const T along = (tw_at(i) - s.tw[j]) * s.inv[j];
    return s.colour[j] + along * (s.colour[j + 1] - s.colour[j]);
  });
}

}  // namespace

template <class T>
void shade_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                const SpanPixels<T>& span, const T* tw, int x0, int y, float bound_lsb, Image& frame) {
  if constexpr (std::is_same_v<T, float>)  // the same computation, a vector of pixels at a time
    if (ctx.staging && ctx.staging->kernel) return ctx.staging->kernel(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
  const PlaneT<T>* planes = t.varying;
  const Vec3<T> dn = b.normal - a.normal, dp = b.position - a.position;
  auto along_span = [&](T w) { return lit(ctx, a.normal + w * dn, a.position + w * dp); };
  switch (ctx.varyings) {
    case VaryingPlanes::None:
      if (ctx.rate > 1 && span.count >= kCoarseFrom) {
        shade_coarse(ctx, t, x0, span.count, y, bound_lsb, frame, along_span,
                     [&](int i) { return span_tw(ctx, span, a, b, tw, i); });
        break;
      }
      shade_pixels(t, x0, span.count, y, bound_lsb, frame,
                   [&](int i, int) { return along_span(span_tw(ctx, span, a, b, tw, i)); });
      break;
    case VaryingPlanes::Perspective:  // a = plane_{a/w} * (1 / plane_{1/w}), lp_bld_interp.c
      shade_pixels(t, x0, span.count, y, bound_lsb, frame, [&](int, int x) {
        const T w = T(1) / t.oow.at(x, y);
        Vec3<T> n, p;
        for (int k = 0; k < 3; ++k) {
          n[k] = planes[k].at(x, y) * w;
          p[k] = planes[k + 3].at(x, y) * w;
        }
        return lit(ctx, n, p);
      });
      break;
    case VaryingPlanes::Linear:
      shade_pixels(t, x0, span.count, y, bound_lsb, frame, [&](int, int x) {
        Vec3<T> n, p;
        for (int k = 0; k < 3; ++k) {
          n[k] = planes[k].at(x, y);
          p[k] = planes[k + 3].at(x, y);
        }
        return lit(ctx, n, p);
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
