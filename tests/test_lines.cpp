// Points and lines against llvmpipe, rendered live: random ones, many with their ends on pixel
// centres, edges and corners (where the diamond-exit rule and the snapping's rounding decide), lit
// and unlit, in orthographic and perspective views, many clipped. `plane` must equal Mesa on every
// pixel, as it does on triangles. A Mesa* suite: ./test runs those without leak checking (Mesa's
// JIT keeps allocations LeakSanitizer cannot name).
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "cli/renderer_registry.h"
#include "compare/compare.h"
#include "core/renderer.h"
#include "core/view.h"

namespace pcphong {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// A position in [lo, hi), a third of them on the quarter-pixel grid of an orthographic view that
// maps a unit to a pixel (so ends fall on centres, edges and corners), the others anywhere.
struct Positions {
  std::mt19937 rng;
  float in(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  float coordinate(float lo, float hi) {
    const float v = in(lo, hi);
    return rng() % 3 == 0 ? std::round(v * 4.0f) / 4.0f : v;
  }
  glm::vec3 normal() {
    const glm::vec3 n(in(-1, 1), in(-1, 1), in(0.2f, 1));
    return glm::normalize(n);
  }
};

// Lines and points of both kinds: lit ones (normals), unlit ones with vertex colours.
Scene random_points_and_lines(bool perspective, unsigned seed) {
  Positions r{std::mt19937(seed)};
  Scene s;
  s.name = std::string(perspective ? "random lines, perspective" : "random lines, orthographic") + ", seed " + std::to_string(seed);
  Material m;
  m.base_color = {0.8f, 0.6f, 0.4f};
  m.metallic = 0.3f;
  m.roughness = 0.4f;
  s.materials = {m};
  auto position = [&] {
    if (!perspective) return glm::vec3(r.coordinate(-170, 170), r.coordinate(-130, 130), r.in(-9.5f, -0.5f));
    return glm::vec3(r.in(-6, 6), r.in(-4.5f, 4.5f), r.in(-12, 1.5f));  // some behind the eye: clipped
  };
  for (int k = 0; k < 4; ++k) {
    Mesh mesh;
    mesh.name = "mesh " + std::to_string(k);
    mesh.topology = k < 2 ? Topology::Lines : Topology::Points;
    mesh.lit = k % 2 == 0;
    mesh.material = 0;
    const int vertices = mesh.topology == Topology::Lines ? 4000 : 3000;
    for (int i = 0; i < vertices; ++i) {
      // Short lines as well as long ones: the second end near the first half the time.
      const glm::vec3 p = (mesh.topology == Topology::Lines && i % 2 == 1 && r.rng() % 2)
                              ? mesh.positions.back() + glm::vec3(r.coordinate(-6, 6), r.coordinate(-6, 6), r.in(-0.3f, 0.3f))
                              : position();
      mesh.positions.push_back(p);
      mesh.normals.push_back(mesh.lit ? r.normal() : glm::vec3(0.0f));
      if (!mesh.lit) mesh.colors.push_back({r.in(0, 1), r.in(0, 1), r.in(0, 1), 1.0f});
      mesh.indices.push_back(std::uint32_t(i));
    }
    s.meshes.push_back(mesh);
    s.instances.push_back({k, glm::dmat4(1.0)});
  }
  Camera c;
  c.name = "view";
  if (perspective) {
    c.yfov = 1.0, c.znear = 0.5, c.zfar = 20.0;
  } else {
    c.projection = Camera::Projection::Orthographic;
    c.xmag = kWidth / 2.0, c.ymag = kHeight / 2.0, c.znear = 0.1, c.zfar = 10.0;
  }
  s.cameras = {c};
  Light sun;
  sun.direction = glm::normalize(glm::dvec3(0.3, -0.4, -1.0));
  s.lights = {sun};
  return s;
}

void expect_identical(const Scene& scene, const std::string& model, Interp interp) {
  const View view = make_view(scene, 0, {kWidth, kHeight});
  RenderOptions o;
  o.model = model;
  o.interp = interp;
  const Image mesa = make_renderer("mesa")->render(scene, view, o);
  const Image cpu = make_renderer("cpu")->render(scene, view, o);
  const CompareResult r = compare_images(mesa, cpu, {});
  EXPECT_GT(r.covered, 15000u) << scene.name;  // a real test: most of the primitives are drawn
  EXPECT_EQ(r.coverage_mismatches, 0u) << scene.name << ", " << model;
  EXPECT_EQ(r.identical, r.covered) << scene.name << ", " << model << ": worst at (" << r.worst_x << ", " << r.worst_y << ")";
}

// Three seeds: the ends on pixel centres' rows and columns are a few in each (setup_lines.cpp).
TEST(MesaPointsAndLines, PlaneEqualsLlvmpipeOnEveryPixelOrthographic) {
  for (unsigned seed : {11u, 12u, 13u}) {
    const Scene scene = random_points_and_lines(false, seed);
    expect_identical(scene, "plane", Interp::Smooth);
    expect_identical(scene, "plane-noperspective", Interp::NoPerspective);
  }
}

TEST(MesaPointsAndLines, PlaneEqualsLlvmpipeOnEveryPixelPerspectiveAndClipped) {
  for (unsigned seed : {11u, 12u}) {
    const Scene scene = random_points_and_lines(true, seed);
    expect_identical(scene, "plane", Interp::Smooth);
    expect_identical(scene, "plane-noperspective", Interp::NoPerspective);
  }
}

}  // namespace
}  // namespace pcphong
