// Scenes built by the tests themselves, shared by more than one test file.
#pragma once
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene.h"
#include "scene/builtin_scenes.h"

namespace pcphong {

// The built-in scenes the every-scene tests draw at 320x240 and smaller: all but `shells`, whose
// 98,400 triangles are there under a pixel each, as tiny's are, and which its own tests draw at
// the sizes where its spans are a few pixels (test_wide.cpp, CTest's shells gates). Drawn by every
// such test under the sanitizers, it cost CI most of a minute.
inline std::vector<std::reference_wrapper<const BuiltinScene>> every_scene_test_scenes() {
  std::vector<std::reference_wrapper<const BuiltinScene>> out;
  for (const BuiltinScene& b : builtin_scenes())
    if (b.name != "shells") out.emplace_back(b);
  return out;
}

// Thin slivers (a twentieth as wide as long), 2-6 px long, at depths 2-8, each vertex with its own random normal: many covered
// pixel centres lie beyond their span's ends (coverage comes from the snapped vertices, the ends
// from the unsnapped edges).
inline Scene sliver_scene() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  auto in = [&](float lo, float hi) { return lo + (hi - lo) * u(rng); };
  auto random_normal = [&] {
    for (;;) {
      glm::vec3 v(in(-1, 1), in(-1, 1), in(-1, 1));
      const float l = glm::length(v);
      if (l > 0.1f && l <= 1.0f) return glm::vec3(v.x, v.y, std::abs(v.z)) / l;
    }
  };
  Scene s;
  s.name = "slivers";
  Mesh m;
  for (int t = 0; t < 20000; ++t) {
    const glm::vec3 c(in(-2, 2), in(-1.5f, 1.5f), in(-8, -2));
    const float size = in(0.005f, 0.03f), a = in(0, 6.283f);
    const glm::vec3 d1(std::cos(a) * size * 3, std::sin(a) * size * 3, in(-1, 1) * size * 6);
    const glm::vec3 d2(-std::sin(a) * size * 0.05f, std::cos(a) * size * 0.05f, in(-1, 1) * size);
    for (const glm::vec3& p : {c, c + d1, c + d2 + 0.5f * glm::vec3(d1.x, d1.y, 0.0f)}) {
      m.indices.push_back(std::uint32_t(m.positions.size()));
      m.positions.push_back(p);
      m.normals.push_back(random_normal());
    }
  }
  m.material = 0;
  s.meshes.push_back(m);
  s.instances.push_back({});
  Material& material = s.materials.emplace_back();
  material.name = "sliver";
  material.base_color = glm::vec3(0.8f, 0.7f, 0.6f);
  material.metallic = material.roughness = 0.3f;
  material.double_sided = true;
  Camera cam;
  cam.yfov = 0.9;
  cam.znear = 0.5;
  cam.zfar = 50.0;
  s.cameras.push_back(cam);
  return s;
}

// Long, nearly horizontal slivers (tens of pixels wide, a pixel or two high) receding in depth,
// each vertex with its own normal: rows of many pixels whose ends, taken where the row meets the
// unsnapped edges, fall short of what coverage reaches, so the vector path meets pixels beyond
// the span's ends.
inline Scene flat_sliver_scene() {
  Scene s = sliver_scene();
  Mesh& m = s.meshes[0];
  m.positions.clear();
  m.normals.clear();
  m.indices.clear();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  auto in = [&](float lo, float hi) { return lo + (hi - lo) * u(rng); };
  for (int t = 0; t < 3000; ++t) {
    const glm::vec3 c(in(-2.5f, 1.5f), in(-1.5f, 1.5f), in(-6, -2));
    const float length = in(0.3f, 1.2f), height = in(0.002f, 0.02f), slope = in(-0.01f, 0.01f);
    const glm::vec3 a = c, b = c + glm::vec3(length, slope * length, -in(0.5f, 3.0f)),
                    d = c + glm::vec3(in(0.1f, 0.9f) * length, height, -in(0.0f, 1.5f));
    for (const glm::vec3& p : {a, b, d}) {
      m.indices.push_back(std::uint32_t(m.positions.size()));
      m.positions.push_back(p);
      m.normals.push_back(glm::normalize(glm::vec3(in(-1, 1), in(-1, 1), 1.0f)));
    }
  }
  return s;
}

}  // namespace pcphong
