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
float max_channel(const glm::vec3& v) { return std::max({v.r, v.g, v.b}); }
}  // namespace

float colour_sensitivity(const SpanEnd& a, const SpanEnd& b, const PhongMaterial& m,
                         const std::vector<EyeLight>& lights, bool orthographic) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr float kHalfPi = 1.5707964f;
  const glm::vec3 origin(0.0f);
  const float n_min = distance_to_segment(origin, a.normal, b.normal);
  const float dp = glm::length(b.position - a.position);
  if (!(n_min > 0.0f)) return kInf;
  const float theta_n = kHalfPi * glm::length(b.normal - a.normal) / n_min;
  float theta_v = 0.0f;
  if (!orthographic) {
    const float p_min = distance_to_segment(origin, a.position, b.position);
    if (!(p_min > 0.0f)) return kInf;
    theta_v = kHalfPi * dp / p_min;
  }
  const float kd = max_channel(m.diffuse), ks = max_channel(m.specular), s = m.shininess;
  double total = 0.0;
  for (const EyeLight& l : lights) {
    float theta_l = 0.0f, att = 1.0f, datt = 0.0f;
    if (l.type != 0) {
      const float d = distance_to_segment(l.position, a.position, b.position);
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

}  // namespace pcphong
