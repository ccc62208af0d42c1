// Stage 6, shade: adaptive:TOL's shading points of a span (ShadeContext::chord_tolerance), chosen
// top down. The span is lit first at its top points, every kTop-th pixel and its last. Each top
// window between two of them is interpolated whole where its chord bound (chord_bound.h) is within
// the tolerance; else in halves, or else in quarters (kWindow pixels), where the bound of its
// longest half or quarter is. Else it is refined: lit at its every kWindow-th pixel, and each of
// those windows is decided alike, whole, halves or quarters, else lit at every pixel. A window
// none of whose pixels between its points passes the depth test draws nothing of what it would
// interpolate: it is taken whole, with bound 0, and not decided (SpanCoverage).
// decide_window is the specification; the wide kernel decides a vector of full windows at a time
// with the same floats (shade_wide.cpp, WindowStrides), and both plan the span with plan_shading,
// so both light the same points.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/lighting.h"
#include "cpu/chord_bound.h"

namespace pcphong {

constexpr int kTop = 32;    // a top window's pixels
constexpr int kWindow = 8;  // a refined window's pixels: a top window's quarter

// Which pixels of the span pass the depth test before it is shaded (its pixels are distinct, so
// each is tested against what was there before the span): bit i of word i / 64.
struct SpanCoverage {
  std::vector<std::uint64_t> bits;
  void reset(int count) { bits.assign(std::size_t(count + 63) / 64, 0); }
  void set(int i) { bits[std::size_t(i) >> 6] |= std::uint64_t(1) << (i & 63); }
  // Whether a pixel in [from, to) passes.
  bool any(int from, int to) const {
    for (int i = from; i < to;) {
      const std::uint64_t word = bits[std::size_t(i) >> 6] >> (i & 63);
      const int span = std::min(64 - (i & 63), to - i);
      if (span < 64 ? (word & ((std::uint64_t(1) << span) - 1)) != 0 : word != 0) return true;
      i += span;
    }
    return false;
  }
  // The window between pixels p0 and p1 (its points) interpolates pixels p0 + 1 .. p1 - 1.
  bool shows(int p0, int p1) const { return any(p0 + 1, p1); }
};

// Points lit with their terms, as the lighting left them: t_w and varyings, and each light's N.L
// and max(R.V, 0) (core/lighting.h), one array per light.
struct WindowPoints {
  const float* tw = nullptr;
  const float* varying[6] = {};  // normal xyz, position xyz, at t_w as the pixels take them
  const float* ndl[kMaxLights] = {};
  const float* rdv[kMaxLights] = {};
};

// Point k as window_chord takes it (ndl and rdv: per light, gathered into the arrays given).
WindowEnd window_end(const WindowPoints& points, int k, int lights, float* ndl, float* rdv);

// A window's decision: the stride of its points (its length `window`, window / 2 or window / 4;
// 0: none is within the tolerance) and the largest bound of its segments.
struct WindowPlan {
  int stride = 0;
  float bound_lsb = 0;
};

// The window from pixel p0 to p1 (p1 - p0 <= window) between the points k and k + 1 of `points`,
// within tolerance_lsb; tw_at(i) is pixel i's t_w, as the span's pixels take it (shade.h, span_tw).
template <class TwAt>
WindowPlan decide_window(const ChordSpan& chord, const WindowPoints& points, int k, int window, int p0, int p1,
                         float tolerance_lsb, TwAt tw_at) {
  float ndl[2][kMaxLights], rdv[2][kMaxLights];
  const WindowEnd e0 = window_end(points, k, chord.lights, ndl[0], rdv[0]);
  const WindowEnd e1 = window_end(points, k + 1, chord.lights, ndl[1], rdv[1]);
  const float tw0 = points.tw[k], tw1 = points.tw[k + 1], dw = tw1 - tw0;
  const WindowChord w = window_chord(chord, dw, e0, e1);
  const float whole = chord_lsb(w, 1.0f);
  if (whole <= tolerance_lsb) return {window, whole};
  if (dw == 0.0f) return {window, w.slack_lsb};  // one t_w, one colour
  // chord_lsb rises with phi, in floats too: the worst half or quarter is the longest one.
  const float inv_dw = 1.0f / std::abs(dw);
  for (int stride : {window / 2, window / 4}) {
    if (p0 + stride >= p1) continue;  // a short last window has no point at this stride
    float longest = 0.0f, prev = tw0;
    for (int q = p0 + stride;; q += stride) {
      const float at = q < p1 ? tw_at(q) : tw1;
      longest = std::max(longest, std::min(1.0f, std::abs(at - prev) * inv_dw));
      prev = at;
      if (q >= p1) break;
    }
    const float worst = chord_lsb(w, longest);
    if (worst <= tolerance_lsb) return {stride, worst};
  }
  return {0, 0.0f};
}

// The points a span lights after its top points, with their terms: first each refined top
// window's (its pixels p0, p0 + kWindow, ... below p1, and p1: its ends again, so that each of its
// windows is two points side by side), then the inner points of the top windows interpolated in
// halves or quarters (p0 + stride, ... below p1), all in the top windows' order.
struct RefinedPoints {
  std::vector<int> pixel;
  std::vector<int> first;  // per top window: its first point here, or -1 (interpolated whole)
  int refined = 0;         // the refined windows' points, pixel[0 .. refined)
  int count = 0;
};
void refined_points(int count, const WindowPlan* top, RefinedPoints& out);

// A plan's point: a top point, a refined point (RefinedPoints) or an extra, lit for the plan alone.
enum class PointFrom : int { Top = 0, Refined = 1, Extra = 2 };
inline int point_source(PointFrom kind, int index) { return (index << 2) | int(kind); }
inline PointFrom point_kind(int source) { return PointFrom(source & 3); }
inline int point_index(int source) { return source >> 2; }

// The span's shading points in order, and the windows lit at every pixel as runs of pixels
// [lit_from, lit_to) (their pixels are lit where they stand, as a span's are: the wide kernel
// stages them with other spans'). The arrays only grow (a span's plan writes no more than its
// count + 1 entries of each), so that planning a span costs no allocation and no clearing.
struct ShadingPlan {
  int points = 0, extras = 0;
  std::vector<int> pixel;        // points: ascending, from 0 to count - 1
  std::vector<int> from;         // points: point_source
  std::vector<int> extra;        // extras: their pixels
  std::vector<float> extra_tw;   // extras: their t_w
  std::vector<int> lit_from, lit_to;
  float bound_lsb = 0;           // the largest bound of the span's interpolated segments
};

// The plan of a span of `count` pixels from its top windows' decisions and its refined windows'
// (sub[i]: the window between refined points i and i + 1 of one refined top window).
template <class TwAt>
void plan_shading(int count, const WindowPlan* top, const RefinedPoints& refined, const WindowPlan* sub, TwAt tw_at,
                  ShadingPlan& plan) {
  const int last = count - 1, windows = (last + kTop - 1) / kTop;
  for (std::vector<int>* v : {&plan.pixel, &plan.from, &plan.extra})
    if (v->size() < std::size_t(count + 1)) v->resize(std::size_t(count + 1));
  if (plan.extra_tw.size() < std::size_t(count + 1)) plan.extra_tw.resize(std::size_t(count + 1));
  plan.lit_from.clear();
  plan.lit_to.clear();
  plan.bound_lsb = 0.0f;
  int n = 0, extras = 0;
  auto point = [&](int source, int pixel) {
    plan.pixel[std::size_t(n)] = pixel;
    plan.from[std::size_t(n++)] = source;
  };
  // A refined window from p0 (its point already planned) to p1 at `stride` (0: lit at every pixel).
  auto refined_window = [&](int p0, int p1, const WindowPlan& w) {
    if (w.stride == 0) {
      if (!plan.lit_to.empty() && plan.lit_to.back() == p0) plan.lit_to.back() = p1;
      else {
        plan.lit_from.push_back(p0);
        plan.lit_to.push_back(p1);
      }
      return;
    }
    plan.bound_lsb = std::max(plan.bound_lsb, w.bound_lsb);
    for (int q = p0 + w.stride; q < p1; q += w.stride) {
      point(point_source(PointFrom::Extra, extras), q);
      plan.extra[std::size_t(extras)] = q;
      plan.extra_tw[std::size_t(extras++)] = tw_at(q);
    }
  };
  for (int k = 0; k < windows; ++k) {
    const int p0 = k * kTop, p1 = std::min(p0 + kTop, last), group = refined.first[std::size_t(k)];
    point(point_source(PointFrom::Top, k), p0);
    if (top[k].stride > 0) {  // whole, or its inner points
      plan.bound_lsb = std::max(plan.bound_lsb, top[k].bound_lsb);
      for (int i = group; group >= 0 && i < refined.count && refined.pixel[std::size_t(i)] < p1; ++i)
        point(point_source(PointFrom::Refined, i), refined.pixel[std::size_t(i)]);
      continue;
    }
    for (int i = group;; ++i) {
      const int q0 = refined.pixel[std::size_t(i)], q1 = refined.pixel[std::size_t(i) + 1];
      if (i > group) point(point_source(PointFrom::Refined, i), q0);
      refined_window(q0, q1, sub[i]);
      if (q1 >= p1) break;
    }
  }
  point(point_source(PointFrom::Top, windows), last);
  plan.points = n;
  plan.extras = extras;
}

}  // namespace pcphong
