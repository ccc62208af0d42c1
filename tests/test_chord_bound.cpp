// The chord bound (cpu/chord_bound.h, docs/shading-bound.md) holds on random segments: the float
// lit colour at any point of a window strays from the straight line between its lit ends by no
// more than chord_lsb, for the whole window and for sub-segments of it, with every kind of light,
// exponents from 1 to 128, normals of any spread and lights near the surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/lighting.h"
#include "core/shader_math.h"
#include "cpu/chord_bound.h"

namespace pcphong {
namespace {

struct Lit {
  glm::vec3 colour;
  float ndl[kMaxLights], rdv[kMaxLights];
};

Lit light_at(const SpanEnd& a, const SpanEnd& b, float w, const PhongMaterial& m, const std::vector<EyeLight>& lights,
             bool ortho) {
  Lit out{};
  const glm::vec3 n = shader_normalize(a.normal + w * (b.normal - a.normal));
  out.colour = phong_as<float>(m, lights, n, a.position + w * (b.position - a.position), ortho, out.ndl, out.rdv);
  return out;
}

glm::vec3 random_unit(std::mt19937& g) {
  std::normal_distribution<float> n;
  glm::vec3 v(n(g), n(g), n(g));
  return glm::normalize(v);
}

TEST(ChordBound, NeverExceededOnRandomSegments) {
  std::mt19937 g(2026);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const float exponents[] = {1.0f, 1.5f, 2.0f, 5.0f, 32.0f, 128.0f};
  int checked = 0, tight = 0, bounded = 0, saturated = 0;
  double worst_ratio = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool ortho = trial % 7 == 0;
    SpanEnd a, b;
    const glm::vec3 n0 = random_unit(g);
    const float spread = std::pow(10.0f, -3.0f + 3.0f * u01(g));  // 0.001 .. 1
    a.normal = n0 * (0.5f + u01(g));
    b.normal = glm::normalize(n0 + spread * random_unit(g)) * (0.5f + u01(g));
    a.position = glm::vec3(4 * u01(g) - 2, 4 * u01(g) - 2, -0.5f - 20 * u01(g));
    b.position = a.position + random_unit(g) * std::pow(10.0f, -2.0f + 2.0f * u01(g));
    PhongMaterial m;
    m.diffuse = glm::vec3(u01(g), u01(g), u01(g));
    m.specular = glm::vec3(u01(g));
    m.ambient = 0.05f * m.diffuse;
    m.shininess = exponents[trial % 6];
    std::vector<EyeLight> lights;
    for (int k = 0, n = 1 + trial % 3; k < n; ++k) {
      EyeLight l;
      l.type = (trial / 3 + k) % 3;
      l.to_light = random_unit(g);
      l.position = a.position + random_unit(g) * (0.2f + 5 * u01(g));
      l.spot_direction = glm::normalize(a.position - l.position + 0.3f * random_unit(g));
      l.cos_outer = 0.7f + 0.2f * u01(g);
      l.cos_inner = l.cos_outer + 0.1f * u01(g);
      l.range = trial % 5 == 0 ? 1.0f + 6 * u01(g) : 0.0f;
      l.color = glm::vec3(0.5f + 2 * u01(g), 0.5f + 2 * u01(g), 0.5f + 2 * u01(g));
      lights.push_back(l);
    }
    const ChordSpan span = chord_span(a, b, m, lights, ortho);
    // A window [w0, w1] of the span, and a sub-segment [s0, s1] of it.
    const float w0 = u01(g), w1 = std::min(1.0f, w0 + std::pow(10.0f, -3.0f + 3.0f * u01(g)));
    const float s0 = w0 + (w1 - w0) * 0.5f * u01(g), s1 = s0 + (w1 - s0) * u01(g);
    const Lit e0 = light_at(a, b, w0, m, lights, ortho), e1 = light_at(a, b, w1, m, lights, ortho);
    auto end = [&](float w, const Lit& l) {
      return WindowEnd{a.normal + w * (b.normal - a.normal), a.position + w * (b.position - a.position), l.ndl, l.rdv};
    };
    const WindowChord window = window_chord(span, w1 - w0, end(w0, e0), end(w1, e1));
    if (!window.bounded) continue;
    ++bounded;
    saturated += window.saturated;
    const Lit q0 = light_at(a, b, s0, m, lights, ortho), q1 = light_at(a, b, s1, m, lights, ortho);
    struct Segment {
      float from, to;
      const Lit *c0, *c1;
      float bound;
    };
    const Segment segments[] = {{w0, w1, &e0, &e1, chord_lsb(window, 1.0f)},
                                {s0, s1, &q0, &q1, chord_lsb(window, (s1 - s0) / (w1 - w0))}};
    for (const Segment& s : segments) {
      if (!(s.to > s.from) || !std::isfinite(s.bound)) continue;
      float worst = 0;
      for (int i = 1; i < 32; ++i) {
        const float t = i / 32.0f, w = s.from + t * (s.to - s.from);
        const glm::vec3 c = light_at(a, b, w, m, lights, ortho).colour;
        const glm::vec3 chord = s.c0->colour + t * (s.c1->colour - s.c0->colour);
        // As the frame writes them: clamped to [0, 1] (image.h, to_unorm8; eq. B10).
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, 255.0f * std::abs(std::clamp(c[k], 0.0f, 1.0f) - std::clamp(chord[k], 0.0f, 1.0f)));
      }
      ++checked;
      ASSERT_LE(worst, s.bound) << "trial " << trial << " s " << m.shininess << " window " << w0 << ".." << w1;
      if (s.bound < 1.0f) ++tight;
      if (s.bound > 0.01f) worst_ratio = std::max(worst_ratio, double(worst / s.bound));
    }
  }
  std::printf(
      "chord bound: %d segments checked (%d spans bounded, %d saturated), %d with a bound under 1 LSB, worst error/bound "
      "%.3f\n",
      checked, bounded, saturated, tight, worst_ratio);
  EXPECT_GT(checked, 10000);
  EXPECT_GT(tight, 1000);     // the bound is useful, not only safe
  EXPECT_GT(saturated, 100);  // eq. B10 is exercised
}

}  // namespace
}  // namespace pcphong
