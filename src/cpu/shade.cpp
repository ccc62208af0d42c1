#include "cpu/shade.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/shader_math.h"
#include "cpu/shade_wide.h"
#include "cpu/shading_plan.h"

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

// rate:N on a span of at least kCoarseFrom pixels (models/rate.cpp): the shading points
// (coarse_point) lit along the span as every pixel is, then each pixel's colour interpolated in
// t_w between its segment's two points, c_k0 + s (c_k1 - c_k0) with s = (t_w - t_w,k0) *
// inv_k0, inv = 1 / (t_w,k1 - t_w,k0) once a segment (0 where the two are equal); a point
// takes its own colour. `colour_at(w)` lights the span at t_w = w; `tw_at(i)` is pixel i's t_w.
template <class T, class LitAt, class TwAt>
void shade_coarse(const ShadeContext& ctx, const SetupTriangleT<T>& t, int x0, int count, int y, float bound_lsb,
                  Image& frame, LitAt colour_at, TwAt tw_at, const SpanEnd* const* span_ends) {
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
  if constexpr (std::is_same_v<T, float>)  // the shading's bound is recorded too
    if (!frame.error_bound_lsb.empty() && span_ends)
      bound_lsb = std::min(255.0f, bound_lsb + coarse_shading_bound(ctx, *span_ends[0], *span_ends[1], s.tw.data(), points));
  shade_pixels(t, x0, count, y, bound_lsb, frame, [&](int i, int) {
    const std::size_t j = std::size_t(i / rate);
    if (i % rate == 0) return s.colour[j];                                  // a shading point
    if (i == count - 1) return s.colour[std::size_t(points - 1)];           // the last one
    const T along = (tw_at(i) - s.tw[j]) * s.inv[j];
    return s.colour[j] + along * (s.colour[j + 1] - s.colour[j]);
  });
}

}  // namespace

glm::vec4 blend_over(const glm::vec4& dst, const glm::vec3& colour, float alpha) {
  glm::vec4 out;
  for (int k = 0; k < 3; ++k) out[k] = colour[k] * alpha + dst[k] * (1.0f - alpha);
  out.a = alpha + dst.a * (1.0f - alpha);
  for (int k = 0; k < 4; ++k)
    if (std::isnan(out[k])) out[k] = 0.0f;  // as shade_inputs.cpp writes a NaN colour
  return out;
}

float coarse_shading_bound(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, const float* point_tw, int points,
                           bool varying) {
  const glm::vec3 dn = b.normal - a.normal, dp = b.position - a.position;
  ChordSpan chord = chord_span(a, b, *ctx.material, *ctx.lights, ctx.orthographic);
  if (varying) chord.kd3 = chord.ka3 = glm::vec3(0.0f);  // the lowest coefficients: nothing saturates
  float ndl[2][kMaxLights], rdv[2][kMaxLights], largest = 0.0f;
  WindowEnd end[2];
  for (int k = 0; k < points; ++k) {
    const float w = point_tw[k];
    WindowEnd& e = end[k & 1];
    e = {a.normal + w * dn, a.position + w * dp, ndl[k & 1], rdv[k & 1]};
    glm::vec3 n = shader_normalize(e.normal);
    if (ctx.flip_normal) n = -n;
    phong_as<float>(*ctx.material, *ctx.lights, n, e.position, ctx.orthographic, ndl[k & 1], rdv[k & 1]);
    if (k > 0)
      largest = std::max(largest, chord_lsb(window_chord(chord, w - point_tw[k - 1], end[(k - 1) & 1], e), 1.0f));
  }
  return largest;
}

namespace {

// Which of the span's pixels pass the depth test, as shade_pixels tests them (SpanCoverage); false
// where none does.
bool span_coverage(const SetupTriangle& t, int x0, int count, int y, const Image& frame, SpanCoverage& out) {
  out.reset(count);
  bool shows = false;
  for (int i = 0; i < count; ++i)
    if (float(std::clamp(t.z.at(x0 + i, y), 0.0f, 1.0f)) < frame.depth[frame.index(x0 + i, y)]) {
      out.set(i);
      shows = true;
    }
  return shows;
}

// Points lit with each light's N.L and R.V kept, for the chord bound (shading_plan.h).
struct LitPoints {
  std::vector<float> tw, varying[6], ndl[kMaxLights], rdv[kMaxLights];
  void resize(std::size_t n) {
    for (std::vector<float>* v : {&tw, &varying[0], &varying[1], &varying[2], &varying[3], &varying[4], &varying[5]})
      v->resize(n);
    for (int j = 0; j < kMaxLights; ++j) {
      ndl[j].resize(n);
      rdv[j].resize(n);
    }
  }
  WindowPoints view() const {
    WindowPoints p{tw.data()};
    for (int k = 0; k < 6; ++k) p.varying[k] = varying[k].data();
    for (int j = 0; j < kMaxLights; ++j) {
      p.ndl[j] = ndl[j].data();
      p.rdv[j] = rdv[j].data();
    }
    return p;
  }
};

// adaptive:TOL on a span of at least kCoarseFrom pixels (ShadeContext::chord_tolerance): the top
// points lit with their terms and the top windows decided; the refined windows' points lit with
// their terms and those windows decided; the plan (shading_plan.h) and its points lit; then each
// pixel's colour interpolated in t_w between the points either side of it, as shade_coarse
// interpolates, a point taking its own colour. The tolerance is the shading's: the exact t_w's
// rounding (`bound_lsb`) is recorded on top of the plan's bound.
void shade_adaptive(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b, int x0,
                    int count, int y, float bound_lsb, Image& frame, const std::function<float(int)>& tw_at) {
  struct Scratch {
    LitPoints top, refined;
    std::vector<WindowPlan> top_plan, sub_plan;
    RefinedPoints refined_at;
    std::vector<float> point_tw, inv;
    std::vector<glm::vec3> colour;
    ShadingPlan plan;
    SpanCoverage coverage;
  };
  thread_local Scratch s;
  const glm::vec3 dn = b.normal - a.normal, dp = b.position - a.position;
  const int last = count - 1, lights = int(ctx.lights->size());
  if (!span_coverage(t, x0, count, y, frame, s.coverage)) return;  // nothing to draw
  const float tolerance = ctx.chord_tolerance;
  // Lit at t_w = w, as lit() lights the varyings there; with `into`, its terms kept there at `at`.
  auto light_at = [&](float w, LitPoints* into = nullptr, std::size_t at = 0) {
    const glm::vec3 normal = a.normal + w * dn, position = a.position + w * dp;
    glm::vec3 n = shader_normalize(normal);
    if (ctx.flip_normal) n = -n;
    float ndl[kMaxLights], rdv[kMaxLights];
    const glm::vec3 c = phong_as<float>(*ctx.material, *ctx.lights, n, position, ctx.orthographic, into ? ndl : nullptr,
                                        into ? rdv : nullptr);
    if (into) {
      into->tw[at] = w;
      for (int i = 0; i < 3; ++i) {
        into->varying[i][at] = normal[i];
        into->varying[i + 3][at] = position[i];
      }
      for (int j = 0; j < lights; ++j) {
        into->ndl[j][at] = ndl[j];
        into->rdv[j][at] = rdv[j];
      }
    }
    return c;
  };
  const ChordSpan chord = chord_span(a, b, *ctx.material, *ctx.lights, ctx.orthographic);
  const int top_points = coarse_points(count, kTop), windows = top_points - 1;
  s.top.resize(std::size_t(top_points));
  for (int k = 0; k < top_points; ++k) light_at(tw_at(coarse_point(k, count, kTop)), &s.top, std::size_t(k));
  s.top_plan.resize(std::size_t(windows));
  const WindowPoints top = s.top.view();
  for (int k = 0; k < windows; ++k) {
    const int p0 = k * kTop, p1 = std::min(p0 + kTop, last);
    s.top_plan[std::size_t(k)] = s.coverage.shows(p0, p1) ? decide_window(chord, top, k, kTop, p0, p1, tolerance, tw_at)
                                                          : WindowPlan{kTop, 0.0f};
  }
  refined_points(count, s.top_plan.data(), s.refined_at);
  const RefinedPoints& r = s.refined_at;
  s.refined.resize(std::size_t(r.count));
  s.sub_plan.resize(std::size_t(r.count));
  for (int i = 0; i < r.count; ++i) light_at(tw_at(r.pixel[std::size_t(i)]), &s.refined, std::size_t(i));
  const WindowPoints refined = s.refined.view();
  for (int k = 0; k < windows; ++k) {
    if (s.top_plan[std::size_t(k)].stride > 0) continue;
    for (int i = r.first[std::size_t(k)]; r.pixel[std::size_t(i)] < std::min(k * kTop + kTop, last); ++i) {
      const int p0 = r.pixel[std::size_t(i)], p1 = r.pixel[std::size_t(i) + 1];
      s.sub_plan[std::size_t(i)] = s.coverage.shows(p0, p1)
                                       ? decide_window(chord, refined, i, kWindow, p0, p1, tolerance, tw_at)
                                       : WindowPlan{kWindow, 0.0f};
    }
  }
  plan_shading(count, s.top_plan.data(), r, s.sub_plan.data(), tw_at, s.plan);
  const std::size_t n = std::size_t(s.plan.points);
  s.point_tw.resize(n);
  s.colour.resize(n);
  s.inv.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    s.point_tw[q] = tw_at(s.plan.pixel[q]);
    s.colour[q] = light_at(s.point_tw[q]);
  }
  for (std::size_t q = 0; q + 1 < n; ++q) {
    const float dtw = s.point_tw[q + 1] - s.point_tw[q];
    s.inv[q] = dtw != 0.0f ? 1.0f / dtw : 0.0f;
  }
  // The pixels in order: each run lit at every pixel, and the interpolated pixels between runs.
  std::size_t q = 0;
  auto interpolated = [&](int i) {
    while (q + 1 < n && s.plan.pixel[q + 1] <= i) ++q;
    if (s.plan.pixel[q] == i) return s.colour[q];  // a shading point
    const float along = (tw_at(i) - s.point_tw[q]) * s.inv[q];
    return s.colour[q] + along * (s.colour[q + 1] - s.colour[q]);
  };
  int from = 0;
  for (std::size_t run = 0; run <= s.plan.lit_from.size(); ++run) {
    const int to = run < s.plan.lit_from.size() ? s.plan.lit_from[run] : count;
    shade_pixels(t, x0 + from, to - from, y, std::min(255.0f, bound_lsb + s.plan.bound_lsb), frame,
                 [&](int i, int) { return interpolated(from + i); });
    if (run == s.plan.lit_from.size()) break;
    from = s.plan.lit_to[run];
    shade_pixels(t, x0 + to, from - to, y, bound_lsb, frame, [&](int i, int) { return light_at(tw_at(to + i)); });
  }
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
      if constexpr (std::is_same_v<T, float>) {
        if (ctx.chord_tolerance > 0.0f && span.count >= kCoarseFrom) {
          shade_adaptive(ctx, t, a, b, x0, span.count, y, bound_lsb, frame,
                         [&](int i) { return span_tw(ctx, span, a, b, tw, i); });
          break;
        }
      }
      if (ctx.rate > 1 && span.count >= kCoarseFrom) {
        const SpanEnd* ends[2] = {nullptr, nullptr};
        if constexpr (std::is_same_v<T, float>) {
          ends[0] = &a;
          ends[1] = &b;
        }
        shade_coarse(ctx, t, x0, span.count, y, bound_lsb, frame, along_span,
                     [&](int i) { return span_tw(ctx, span, a, b, tw, i); }, ends[0] ? ends : nullptr);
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

__attribute__((target_clones("fma", "default"))) void depth_row(const PlaneT<float>& z, int x0, int count, int y,
                                                                float* out) {
  for (int i = 0; i < count; ++i)
    out[i] = std::clamp(z.at(x0 + i, y), 0.0f, 1.0f);
}

void shade_flush(ShadeStaging& staging, Image& frame) {
  if (staging.kernel) shade_flush_wide(staging, frame);
}

template void shade_span(const ShadeContext&, const SetupTriangleT<float>&, const SpanEndT<float>&,
                         const SpanEndT<float>&, const SpanPixels<float>&, const float*, int, int, float, Image&);
template void shade_span(const ShadeContext&, const SetupTriangleT<double>&, const SpanEndT<double>&,
                         const SpanEndT<double>&, const SpanPixels<double>&, const double*, int, int, float, Image&);

}  // namespace pcphong
