// How far the lit colour strays from a straight line between two lit points of a span: the bound
// that adaptive:TOL's shading (shade.h, ShadeContext::chord_tolerance) keeps within its tolerance.
// The derivation is docs/shading-bound.md; the names here are its symbols.
//
// Along a window of a span, between the shading points at t_w = w0 and w1, let u = (w - w0) / dw
// run over [0, 1]. The normal N(u) and the position P(u) are linear in u, the unit vectors n, l, v
// are theirs normalized, and the colour c(u) is Phong's (core/lighting.h). Linear interpolation of
// c between u_a and u_b (a sub-segment of share phi = u_b - u_a) strays from c
//   by at most phi^2 / 8 max |c''|   where c is twice differentiable        (eq. B1),
//   by at most phi / 2 max |c'| + J  where c has a Lipschitz constant and
//                                    the specular gate [N.L > 0] a jump J   (eq. B2),
// summed over the lights' diffuse and specular terms, the smaller of the two for each where both
// hold. The maxima are bounded from the window's ends alone (eqs. B3-B8).
#pragma once
#include <vector>

#include "core/lighting.h"
#include "cpu/raster.h"

namespace pcphong {

// N.L is trusted to keep its sign over a window only beyond this margin: the lighting's float N.L
// is within about 1e-7 of the real number's.
constexpr float kChordSignMargin = 1e-5f;
// Lower bounds of a distance over a window are taken this much smaller, and upper bounds this much
// larger: the float ends' lengths are rounded by a few ulps.
constexpr float kChordShorter = 1.0f - 1e-5f;
constexpr float kChordLonger = 1.0f + 1e-5f;
// A channel whose lit value is at least this all over a window is written as 1 there, lit or
// interpolated (eq. B10): 1 with a margin far above the lit colour's float error (about 1e-6).
constexpr float kChordSaturated = 1.0f + 1e-4f;

// y^m for a whole m >= 0 by squaring, lowest bit first: the wide kernel's order of products.
inline float chord_power(float y, int m) {
  float result = 1.0f, base = y;
  for (; m > 0; m >>= 1) {
    if (m & 1) result = result * base;
    base = base * base;
  }
  return result;
}

// What the span gives every window's bound: the material's largest channels, each light's, and
// the lengths of the span's changes of normal and position.
struct ChordLight {
  int type = 0;               // as EyeLight::type
  glm::vec3 position{0.0f};   // point and spot
  float colour = 0;           // largest channel of colour * intensity
  glm::vec3 colour3{0.0f};    // colour * intensity (eq. B10)
  float range_rate = 0;       // 8 / range with a range window, else 0 (eq. B3)
  float cone_rate = 0;        // 2 / (cos_inner - cos_outer) for a spot, else 0 (eq. B3)
  bool smooth = true;         // no range window and no cone: twice differentiable
};
struct ChordSpan {
  int lights = 0;
  ChordLight light[kMaxLights];
  float kd = 0, ks = 0, ka = 0, shininess = 1;
  glm::vec3 kd3{0.0f}, ka3{0.0f};  // eq. B10
  // eq. B7: for s >= 2, y^s <= y^(m + 2), s y^(s-1) <= s y^(m + 1), s (s-1) y^(s-2) <= s (s-1) y^m
  // with m = floor(s) - 2 (y <= 1); for 1 <= s < 2, m = -1 (docs/shading-bound.md).
  int power = -1;
  float dn = 0, dp = 0;  // |N_b - N_a|, |P_b - P_a|
  bool orthographic = false;
};
ChordSpan chord_span(const SpanEnd& a, const SpanEnd& b, const PhongMaterial& m, const std::vector<EyeLight>& lights,
                     bool orthographic);
// ChordSpan::dn and dp alone: what differs between the spans of one triangle.
struct SpanChanges {
  float dn = 0, dp = 0;
};
inline SpanChanges span_changes(const SpanEnd& a, const SpanEnd& b) {
  return {glm::length(b.normal - a.normal), glm::length(b.position - a.position)};
}

// One end of a window: its (unnormalized) normal and position, and each light's N.L and
// max(R.V, 0) there as the lighting computed them (core/lighting.h; rdv read only where N.L > 0).
struct WindowEnd {
  glm::vec3 normal, position;
  const float* ndl;
  const float* rdv;
};

// The window's bound's terms, in colour units: per light, for its diffuse and its specular term
// apart, the bound of |c''| (m2) and of |c'| (l1) over the window, and the specular gate's jump.
struct WindowChord {
  int lights = 0;
  bool bounded = false;  // false: no bound holds (a normal or a light too near the window)
  float m2_diffuse[kMaxLights], l1_diffuse[kMaxLights], m2_specular[kMaxLights], l1_specular[kMaxLights],
      jump[kMaxLights];
  float slack_lsb = 0;  // float rounding and llvmpipe pow's error (eq. B9)
  // Every channel is at least kChordSaturated all over the window (eq. B10): the colour written
  // is 1 there whether lit or interpolated, and the bound is the slack alone.
  bool saturated = false;
};
// dw: the window's t_w length. Every step is in the order the wide kernel takes it
// (shade_wide.cpp, WholeWindows, computes chord_lsb(window_chord(...), 1) for a vector of
// windows and must give the same floats).
WindowChord window_chord(const ChordSpan& span, float dw, const WindowEnd& end0, const WindowEnd& end1);

// The bound in 8-bit LSB for a sub-segment of the window of share phi (0 < phi <= 1).
float chord_lsb(const WindowChord& w, float phi);

// |v| as the wide kernel computes it: sqrt((z z + y y) + x x).
inline float chord_length(const glm::vec3& v) { return std::sqrt((v.z * v.z + v.y * v.y) + v.x * v.x); }

}  // namespace pcphong
