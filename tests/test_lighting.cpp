// The material mapping and the Phong equation of core/lighting.cpp, on sample vectors worked out
// independently in double. The GLSL twin (shaders/phong.frag) is pinned to it by the conformance
// tests, which compare every shaded pixel of every scene with Mesa.
#include <gtest/gtest.h>

#include <cmath>

#include "core/lighting.h"

namespace pcphong {
namespace {

TEST(Material, MappingOfMetallicRoughness) {
  Material m;
  m.base_color = {0.8f, 0.4f, 0.2f};
  m.metallic = 0.0f;
  m.roughness = 0.5f;
  const PhongMaterial p = phong_material(m);
  EXPECT_FLOAT_EQ(p.diffuse.r, 0.8f);
  EXPECT_FLOAT_EQ(p.specular.g, 0.04f);
  EXPECT_FLOAT_EQ(p.ambient.b, 0.01f);
  EXPECT_FLOAT_EQ(p.shininess, 30.0f);  // alpha = 0.25: 2 / 0.0625 - 2
  m.metallic = 1.0f;
  m.roughness = 0.05f;
  const PhongMaterial q = phong_material(m);
  EXPECT_FLOAT_EQ(q.diffuse.r, 0.0f);
  EXPECT_FLOAT_EQ(q.specular.r, 0.8f);
  EXPECT_FLOAT_EQ(q.shininess, 128.0f);  // capped (llvmpipe pow error, lighting.h)
}

TEST(Phong, DirectionalLightOnSampleVectors) {
  PhongMaterial m;
  m.ambient = glm::vec3(0.1f);
  m.diffuse = glm::vec3(0.5f);
  m.specular = glm::vec3(0.25f);
  m.shininess = 8.0f;
  EyeLight l;
  l.type = 0;
  l.to_light = glm::normalize(glm::vec3(0, 1, 1));
  const glm::vec3 n(0, 1, 0), p(0, 0, -2);
  // N.L = 1/sqrt(2); R = 2 (N.L) N - L = (0, 1, -1)/sqrt(2); V = (0, 0, 1); R.V = -1/sqrt(2) -> 0.
  const double ndl = 1.0 / std::sqrt(2.0);
  const glm::vec3 c = phong(m, {l}, n, p, false);
  EXPECT_NEAR(c.r, 0.1 + 0.5 * ndl, 1e-6);
  // Viewer on the reflection: put the eye so that V = R.
  const glm::vec3 p2 = -glm::normalize(glm::vec3(0, 1, -1)) * 3.0f;
  const glm::vec3 c2 = phong(m, {l}, n, p2, false);
  EXPECT_NEAR(c2.r, 0.1 + 0.5 * ndl + 0.25, 1e-5);
}

TEST(Phong, PointLightFallsOffWithTheSquareOfDistance) {
  PhongMaterial m;
  m.diffuse = glm::vec3(1.0f);
  EyeLight l;
  l.type = 1;
  l.position = glm::vec3(0, 2, -5);
  l.color = glm::vec3(4.0f);
  const glm::vec3 c = phong(m, {l}, glm::vec3(0, 1, 0), glm::vec3(0, 0, -5), false);
  EXPECT_NEAR(c.r, 4.0 / 4.0, 1e-6);  // 1 / d^2 with d = 2, N.L = 1
}

TEST(Phong, SpotConeAndBackFacingLight) {
  PhongMaterial m;
  m.diffuse = glm::vec3(1.0f);
  EyeLight l;
  l.type = 2;
  l.position = glm::vec3(0, 1, -5);
  l.spot_direction = glm::vec3(0, -1, 0);
  l.cos_inner = std::cos(0.1f);
  l.cos_outer = std::cos(0.2f);
  EXPECT_NEAR(phong(m, {l}, glm::vec3(0, 1, 0), glm::vec3(0, 0, -5), false).r, 1.0, 1e-5);  // on axis
  EXPECT_NEAR(phong(m, {l}, glm::vec3(0, 1, 0), glm::vec3(1, 0, -5), false).r, 0.0, 1e-6);  // 45 degrees: outside
  EXPECT_EQ(phong(m, {l}, glm::vec3(0, -1, 0), glm::vec3(0, 0, -5), false).r, 0.0f);        // light behind the surface
}

TEST(Phong, NaNNormalShadesAmbientOnly) {
  // A NaN attribute from a degenerate noperspective clip (clip.cpp) must give the ambient term,
  // as llvmpipe's shader does, and never NaN.
  PhongMaterial m;
  m.ambient = glm::vec3(0.2f);
  m.diffuse = glm::vec3(1.0f);
  const float nan = std::nanf("");
  const glm::vec3 c = phong(m, {default_light()}, glm::vec3(nan), glm::vec3(nan), false);
  EXPECT_FLOAT_EQ(c.r, 0.2f);
}

TEST(Lights, DefaultLightWhenTheSceneHasNone) {
  Scene s;
  const auto lights = eye_lights(s, glm::dmat4(1.0));
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0].type, 0);
}

}  // namespace
}  // namespace pcphong
