#include "cpu/chord_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcphong {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

ChordSpan chord_span(const SpanEnd& a, const SpanEnd& b, const PhongMaterial& m, const std::vector<EyeLight>& lights,
                     bool orthographic) {
  ChordSpan out;
  out.kd = max_channel(m.diffuse);
  out.ks = max_channel(m.specular);
  out.ka = max_channel(m.ambient);
  out.kd3 = m.diffuse;
  out.ka3 = m.ambient;
  out.shininess = m.shininess;
  out.power = m.shininess >= 2.0f ? int(std::floor(m.shininess)) - 2 : -1;
  const SpanChanges changes = span_changes(a, b);
  out.dn = changes.dn;
  out.dp = changes.dp;
  out.orthographic = orthographic;
  for (const EyeLight& l : lights) {
    if (out.lights == kMaxLights) break;
    ChordLight& c = out.light[out.lights++];
    c.type = l.type;
    c.position = l.position;
    c.colour = max_channel(l.color);
    c.colour3 = l.color;
    if (l.type != 0 && l.range > 0.0f) c.range_rate = 8.0f / l.range;
    if (l.type == 2) c.cone_rate = 2.0f / std::max(l.cos_inner - l.cos_outer, 1e-4f);
    c.smooth = c.range_rate == 0.0f && c.cone_rate == 0.0f;
  }
  return out;
}

WindowChord window_chord(const ChordSpan& span, float dw, const WindowEnd& end0, const WindowEnd& end1) {
  WindowChord w;
  w.lights = span.lights;
  dw = std::abs(dw);
  const float DN = dw * span.dn, DP = dw * span.dp;
  // eq. B3: |N(u)| >= (|N_0| + |N_1| - |dN|) / 2 on the window, and so for |P| and |L - P|.
  const float n_w = (((chord_length(end0.normal) + chord_length(end1.normal)) - DN) * 0.5f) * kChordShorter;
  if (!(n_w > 0.0f)) return w;
  const float an = DN / n_w;  // |n'| <= a_n
  float av = 0.0f;
  if (!span.orthographic) {
    const float p_w = (((chord_length(end0.position) + chord_length(end1.position)) - DP) * 0.5f) * kChordShorter;
    if (!(p_w > 0.0f)) return w;
    av = DP / p_w;
  }
  const float kd = span.kd, ks = span.ks, s = span.shininess;
  float specular = 0.0f, magnitude = span.ka;
  glm::vec3 lowest = span.ka3;  // eq. B10: each channel's lower bound on the window
  for (int j = 0; j < span.lights; ++j) {
    const ChordLight& c = span.light[j];
    float al = 0.0f, A = 1.0f, A1 = 0.0f, A2 = 0.0f;  // eq. B3: |l'|, the attenuation and its rates
    if (c.type != 0) {
      const float d_w = (((chord_length(c.position - end0.position) + chord_length(c.position - end1.position)) - DP) * 0.5f) *
                        kChordShorter;
      if (!(d_w * d_w >= 1e-8f)) return w;  // at or below att's clamp (core/lighting.cpp)
      const float inv = 1.0f / d_w;
      al = DP * inv;
      A = inv * inv;
      A1 = (2.0f * al) * A;
      A2 = ((10.0f * al) * al) * A;
      if (c.range_rate > 0.0f) A1 = A1 + (DP * c.range_rate) * A;
      if (c.cone_rate > 0.0f) A1 = A1 + (al * c.cone_rate) * A;
    }
    const float e1 = an + al, b1 = ((4.0f * an) + (3.0f * al)) + av;  // eq. B4: |x'|, |y'|
    const float CA = c.colour * A;
    specular = specular + CA * ks;
    magnitude = magnitude + CA * (kd + ks);
    w.m2_diffuse[j] = w.l1_diffuse[j] = w.m2_specular[j] = w.l1_specular[j] = w.jump[j] = 0.0f;
    const float x0 = end0.ndl[j], x1 = end1.ndl[j];
    // eq. B8: x and y on the window from their ends, by the Lipschitz bound or by the second-order
    // one (|x''| <= 3 e1^2, |y''| <= 3 b1^2: within (3 e1^2) / 8 of the chord), the tighter.
    const float curve_x = ((3.0f * e1) * e1) * 0.125f, curve_y = ((3.0f * b1) * b1) * 0.125f;
    const float x_hi = std::min(((x0 + x1) + e1) * 0.5f, std::max(x0, x1) + curve_x);
    const float x_lo = std::max(((x0 + x1) - e1) * 0.5f, std::min(x0, x1) - curve_x);
    // eq. B10: the attenuation is at least its value at the window's farthest point from the
    // light, one of its ends (a distance is convex along a line); ranges and cones are left out.
    float A_lo = c.type == 0 ? 1.0f : 0.0f;
    if (c.type != 0 && c.smooth) {
      const float far =
          std::max(chord_length(c.position - end0.position), chord_length(c.position - end1.position)) * kChordLonger;
      A_lo = 1.0f / std::max(far * far, 1e-8f);
    }
    const float diffuse_lo = std::max(x_lo, 0.0f);
    for (int ch = 0; ch < 3; ++ch) lowest[ch] = lowest[ch] + (A_lo * c.colour3[ch]) * (span.kd3[ch] * diffuse_lo);
    if (x_hi < -kChordSignMargin) continue;  // unlit on the whole window
    // eq. B8: y = R.V on the window, from its ends where the lighting lit both.
    const bool ends_lit = x0 > 0.0f && x1 > 0.0f;
    const float r0 = ends_lit ? end0.rdv[j] : 0.0f, r1 = ends_lit ? end1.rdv[j] : 0.0f;
    const float y_hi = ends_lit ? std::min(std::min(1.0f, ((r0 + r1) + b1) * 0.5f), std::max(r0, r1) + curve_y) : 1.0f;
    const float y_lo = ends_lit && r0 > 0.0f && r1 > 0.0f ? std::max(((r0 + r1) - b1) * 0.5f, std::min(r0, r1) - curve_y)
                                                          : -1.0f;
    float g0 = 0.0f, g1 = 0.0f, g2 = 0.0f;  // bounds of y^s, s y^(s-1), s (s-1) y^(s-2) on the window (eq. B7)
    if (ks > 0.0f && y_hi > 0.0f) {
      if (span.power >= 0) {
        const float p = chord_power(y_hi, span.power);
        g2 = (s * (s - 1.0f)) * p;
        g1 = s * (y_hi * p);
        g0 = (y_hi * y_hi) * p;
      } else {  // 1 <= s < 2: y^s <= y, s y^(s-1) <= s, s (s-1) y^(s-2) <= s (s-1) / y, unbounded at 0
        g0 = y_hi;
        g1 = s;
        g2 = y_lo > 0.0f ? (s * (s - 1.0f)) / y_lo : kInf;
      }
    }
    const float Cd = c.colour * kd, Cs = c.colour * ks;
    w.l1_diffuse[j] = Cd * (A1 + A * e1);                            // eq. B6
    w.l1_specular[j] = Cs * ((A1 * g0) + ((A * b1) * g1));
    // Where N.L may change sign, the diffuse term has a kink and the gate may switch the specular
    // term: first order only, with the jump (eq. B2).
    const bool crossing = !(x_lo > kChordSignMargin);
    w.jump[j] = crossing ? (Cs * A) * g0 : 0.0f;
    const bool twice = !crossing && c.smooth;
    w.m2_diffuse[j] = twice ? Cd * ((A2 + ((2.0f * A1) * e1)) + ((3.0f * A) * (e1 * e1))) : kInf;  // eq. B5
    const float b2 = b1 * b1;
    w.m2_specular[j] = twice && g2 < kInf
                           ? Cs * (((A2 * g0) + ((((2.0f * A1) * b1) + ((3.0f * A) * b2)) * g1)) + ((A * b2) * g2))
                           : kInf;
  }
  // eq. B9: llvmpipe's pow (1.2e-5 relative, MESA.md) at the two points and at the pixel, the
  // float varyings' rounding amplified s times in the specular term, and a few float roundings of
  // every term at each of them and in the interpolation.
  w.slack_lsb = 255.0f * ((1e-4f * specular) + (1e-5f * magnitude));
  w.saturated = lowest.r >= kChordSaturated && lowest.g >= kChordSaturated && lowest.b >= kChordSaturated;
  w.bounded = true;
  return w;
}

float chord_lsb(const WindowChord& w, float phi) {
  if (!w.bounded) return kInf;
  if (w.saturated) return w.slack_lsb;
  float sum = 0.0f;
  for (int j = 0; j < w.lights; ++j)
    sum = sum + ((std::min(((phi * phi) * w.m2_diffuse[j]) * 0.125f, (phi * w.l1_diffuse[j]) * 0.5f) +  // eqs. B1, B2
                  std::min(((phi * phi) * w.m2_specular[j]) * 0.125f, (phi * w.l1_specular[j]) * 0.5f)) +
                 w.jump[j]);
  return 255.0f * sum + w.slack_lsb;
}

}  // namespace pcphong
