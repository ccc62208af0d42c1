// Stage 6, shade: adaptive:TOL's shading points of a span (ShadeContext::chord_tolerance). The
// span is lit at its window points first, every kWindow-th pixel and its last. Each window between
// two of them is then interpolated whole where its chord bound (chord_bound.h) is within the
// tolerance; else split in halves, or else in quarters, where every half or quarter is; else lit
// at every pixel. decide_window is the specification; the wide kernel decides a vector of whole
// windows at a time with the same floats (shade_wide.cpp, WindowStrides), and both plan the span
// with plan_shading, so both light the same points.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/lighting.h"
#include "cpu/chord_bound.h"

namespace pcphong {

constexpr int kWindow = 8;

// The span's window points as the lighting left them: pixel coarse_point(j, count, kWindow)'s
// t_w and varyings, and each light's N.L and max(R.V, 0) there (core/lighting.h), one array per
// light.
struct WindowPoints {
  const float* tw = nullptr;
  const float* varying[6] = {};  // normal xyz, position xyz, at t_w as the pixels take them
  const float* ndl[kMaxLights] = {};
  const float* rdv[kMaxLights] = {};
};

// Window point k as window_chord takes it (ndl and rdv: per light, gathered into the arrays given).
WindowEnd window_end(const WindowPoints& points, int k, int lights, float* ndl, float* rdv);

// A window's decision: the stride of its points and the largest bound of its segments.
struct WindowPlan {
  int stride = kWindow;  // kWindow, 4, 2 or 1 (every pixel: bound 0)
  float bound_lsb = 0;
};

// Window k, from pixel p0 to p1 (window points k and k + 1), within tolerance_lsb; tw_at(i) is
// pixel i's t_w, as the span's pixels take it (shade.h, span_tw).
template <class TwAt>
WindowPlan decide_window(const ChordSpan& chord, const WindowPoints& points, int k, int p0, int p1, float tolerance_lsb,
                         TwAt tw_at) {
  float ndl[2][kMaxLights], rdv[2][kMaxLights];
  const WindowEnd e0 = window_end(points, k, chord.lights, ndl[0], rdv[0]);
  const WindowEnd e1 = window_end(points, k + 1, chord.lights, ndl[1], rdv[1]);
  const float tw0 = points.tw[k], tw1 = points.tw[k + 1], dw = tw1 - tw0;
  const WindowChord w = window_chord(chord, dw, e0, e1);
  const float whole = chord_lsb(w, 1.0f);
  if (whole <= tolerance_lsb) return {kWindow, whole};
  if (dw == 0.0f) return {kWindow, w.slack_lsb};  // one t_w, one colour
  // chord_lsb rises with phi, in floats too: the worst half or quarter is the longest one.
  const float inv_dw = 1.0f / std::abs(dw);
  for (int stride : {4, 2}) {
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
  return {1, 0.0f};
}

// The span's shading points: the window points and the pixels planned between them; and the
// windows lit at every pixel, as runs of pixels [lit_from, lit_to) (their pixels are lit where they
// stand, as a span's are: the wide kernel stages them with other spans' pixels).
// The arrays only grow (a span's plan writes no more than its count + 1 entries of each), so that
// planning a span costs no allocation and no clearing.
struct ShadingPlan {
  int points = 0, extras = 0;
  std::vector<int> pixel;        // points: ascending, from 0 to count - 1
  std::vector<int> from;         // points: >= 0 that window point; < 0 extra ~from
  std::vector<int> extra;        // extras: the points that are not window points, to be lit
  std::vector<float> extra_tw;   // extras: their t_w
  std::vector<int> lit_from, lit_to;
  float bound_lsb = 0;           // the largest bound of the span's interpolated segments
};

// The plan of a span of `count` pixels. The first `decided` windows' decisions may be given
// (their strides and bounds, as decide_window would give them); the others are decided here.
template <class TwAt>
void plan_shading(const ChordSpan& chord, int count, float tolerance_lsb, const WindowPoints& points, TwAt tw_at,
                  ShadingPlan& plan, const int* strides = nullptr, const float* bounds = nullptr, int decided = 0) {
  const int last = count - 1, windows = (last + kWindow - 1) / kWindow;
  for (std::vector<int>* v : {&plan.pixel, &plan.from, &plan.extra})
    if (v->size() < std::size_t(count + 1)) v->resize(std::size_t(count + 1));
  if (plan.extra_tw.size() < std::size_t(count + 1)) plan.extra_tw.resize(std::size_t(count + 1));
  plan.lit_from.clear();
  plan.lit_to.clear();
  plan.bound_lsb = 0.0f;
  int n = 0, extras = 0;
  for (int k = 0; k < windows; ++k) {
    const int p0 = k * kWindow, p1 = std::min(p0 + kWindow, last);
    plan.pixel[std::size_t(n)] = p0;
    plan.from[std::size_t(n++)] = k;
    const WindowPlan w = k < decided ? WindowPlan{strides[k], bounds[k]}
                                     : decide_window(chord, points, k, p0, p1, tolerance_lsb, tw_at);
    plan.bound_lsb = std::max(plan.bound_lsb, w.bound_lsb);
    if (w.stride == 1) {
      if (!plan.lit_to.empty() && plan.lit_to.back() == p0) plan.lit_to.back() = p1;
      else {
        plan.lit_from.push_back(p0);
        plan.lit_to.push_back(p1);
      }
      continue;
    }
    for (int q = p0 + w.stride; w.stride < kWindow && q < p1; q += w.stride) {
      plan.pixel[std::size_t(n)] = q;
      plan.from[std::size_t(n++)] = ~extras;
      plan.extra[std::size_t(extras)] = q;
      plan.extra_tw[std::size_t(extras++)] = tw_at(q);
    }
  }
  plan.pixel[std::size_t(n)] = last;
  plan.from[std::size_t(n++)] = windows;
  plan.points = n;
  plan.extras = extras;
}

}  // namespace pcphong
