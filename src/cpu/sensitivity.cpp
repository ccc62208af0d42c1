#include "cpu/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcphong {

float distance_to_segment(const glm::vec3& q, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(q - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(q - (a + t * ab));
}

namespace {

// The span's or triangle's extent: lower bounds of |N|, |P| and each light's distance over it,
// and upper bounds of |N_b - N_a| and |P_b - P_a| between any two of its points.
struct Extent {
  float n_min = 0, dn = 0, p_min = 0, dp = 0;
  float d_min[kMaxLights] = {};
};

float sensitivity_of(const Extent& e, const PhongMaterial& m, const std::vector<EyeLight>& lights, bool orthographic) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr float kHalfPi = 1.5707964f;
  if (!(e.n_min > 0.0f)) return kInf;
  const float theta_n = kHalfPi * e.dn / e.n_min, dp = e.dp;
  float theta_v = 0.0f;
  if (!orthographic) {
    if (!(e.p_min > 0.0f)) return kInf;
    theta_v = kHalfPi * dp / e.p_min;
  }
  const float kd = max_channel(m.diffuse), ks = max_channel(m.specular), s = m.shininess;
  double total = 0.0;
  int index = 0;
  for (const EyeLight& l : lights) {
    if (index == kMaxLights) break;
    const float d = e.d_min[index++];
    float theta_l = 0.0f, att = 1.0f, datt = 0.0f;
    if (l.type != 0) {
      if (!(d > 0.0f)) return kInf;
      theta_l = kHalfPi * dp / d;
      att = 1.0f / std::max(d * d, 1e-8f);
      datt = 2.0f * dp / d;
      if (l.range > 0.0f) datt += 8.0f * dp / l.range;
      if (l.type == 2) datt += 2.0f * theta_l / std::max(l.cos_inner - l.cos_outer, 1e-4f);
    }
    const float c = max_channel(l.color) * att;
    total += double(c) * (kd * (theta_n + theta_l) + ks * s * (4.0f * theta_n + 3.0f * theta_l + theta_v) + (kd + ks) * datt);
  }
  return float(255.0 * total);
}

}  // namespace

float colour_sensitivity(const SpanEnd& a, const SpanEnd& b, const PhongMaterial& m,
                         const std::vector<EyeLight>& lights, bool orthographic) {
  const glm::vec3 origin(0.0f);
  Extent e;
  e.n_min = distance_to_segment(origin, a.normal, b.normal);
  e.dn = glm::length(b.normal - a.normal);
  e.dp = glm::length(b.position - a.position);
  if (!orthographic) e.p_min = distance_to_segment(origin, a.position, b.position);
  int index = 0;
  for (const EyeLight& l : lights) {
    if (index == kMaxLights) break;
    e.d_min[index++] = l.type != 0 ? distance_to_segment(l.position, a.position, b.position) : 0.0f;
  }
  return sensitivity_of(e, m, lights, orthographic);
}

float triangle_sensitivity(const WindowVertex (&v)[3], const PhongMaterial& m, const std::vector<EyeLight>& lights,
                           bool orthographic) {
  const glm::vec3 nc = (v[0].normal + v[1].normal + v[2].normal) / 3.0f;
  const glm::vec3 pc = (v[0].position + v[1].position + v[2].position) / 3.0f;
  float rn = 0.0f, rp = 0.0f;
  for (const WindowVertex& w : v) {
    rn = std::max(rn, glm::length(w.normal - nc));
    rp = std::max(rp, glm::length(w.position - pc));
  }
  // A little wider than the rounded float distances (a few ulps each).
  rn *= 1.0001f;
  rp *= 1.0001f;
  Extent e;
  e.n_min = glm::length(nc) - rn;
  e.dn = 2.0f * rn;
  e.dp = 2.0f * rp;
  e.p_min = glm::length(pc) - rp;
  int index = 0;
  for (const EyeLight& l : lights) {
    if (index == kMaxLights) break;
    e.d_min[index++] = l.type != 0 ? glm::length(l.position - pc) - rp : 0.0f;
  }
  return sensitivity_of(e, m, lights, orthographic);
}

}  // namespace pcphong
