// The built-in scene of points and lines (glTF modes 0-3; docs/points-and-lines.md).
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin_parts.h"

namespace pcphong::builtin {
namespace {

// The edges of a uv sphere's quads as lines, lit by the sphere's normals.
Mesh wire_sphere(int slices, int stacks, int material) {
  Mesh m = empty_mesh("wire sphere", material);
  m.topology = Topology::Lines;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const double th = kPi * j / stacks, ph = 2.0 * kPi * i / slices;
      const glm::dvec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(glm::vec3(n));
      m.normals.push_back(glm::vec3(n));
    }
  auto at = [&](int j, int i) { return std::uint32_t(j * slices + (i % slices)); };
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      if (j > 0 && j < stacks) m.indices.insert(m.indices.end(), {at(j, i), at(j, i + 1)});  // latitude
      if (j < stacks) m.indices.insert(m.indices.end(), {at(j, i), at(j + 1, i)});             // longitude
    }
  return m;
}

// A floor grid of long lines running to the horizon and across it, from behind the camera (they
// cross the near plane and the sides of the view) to 80 units ahead; lit, normals up.
Mesh floor_grid(int material) {
  Mesh m = empty_mesh("floor grid", material);
  m.topology = Topology::Lines;
  auto add = [&](glm::dvec3 a, glm::dvec3 b) {
    m.indices.insert(m.indices.end(), {std::uint32_t(m.positions.size()), std::uint32_t(m.positions.size() + 1)});
    m.positions.insert(m.positions.end(), {glm::vec3(a), glm::vec3(b)});
    m.normals.insert(m.normals.end(), {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)});
  };
  for (int k = -20; k <= 20; ++k) add({0.7 * k, -1.2, 4.0}, {0.7 * k, -1.2, -80.0});
  for (int k = 0; k < 40; ++k) {
    const double z = 3.0 - 0.08 * k * k;
    add({-30.0, -1.2, z}, {30.0, -1.2, z});
  }
  return m;
}

// A coloured spiral (a line strip, as the loader makes one: segments) from beside the camera,
// through the near plane, into the distance; unlit, as glTF lines without normals are drawn.
Mesh spiral(int material) {
  Mesh m = empty_mesh("spiral", material);
  m.topology = Topology::Lines;
  m.lit = false;
  constexpr int kPoints = 480;
  for (int k = 0; k < kPoints; ++k) {
    const double t = double(k) / (kPoints - 1), a = 14.0 * kPi * t, r = 1.6 - 0.9 * t;
    m.positions.push_back(glm::vec3(r * std::cos(a) + 0.4, r * std::sin(a) + 0.2, 2.6 - 34.0 * t * t));
    m.normals.push_back(glm::vec3(0.0f));
    m.colors.push_back({float(0.5 + 0.5 * std::cos(a)), float(0.5 + 0.5 * std::sin(1.3 * a)), float(1.0 - t), 1.0f});
    if (k > 0) m.indices.insert(m.indices.end(), {std::uint32_t(k - 1), std::uint32_t(k)});
  }
  return m;
}

// Points on a torus, lit by its normals.
Mesh torus_points(int material) {
  Mesh m = empty_mesh("torus points", material);
  m.topology = Topology::Points;
  constexpr int kAround = 96, kTube = 24;
  for (int i = 0; i < kAround; ++i)
    for (int j = 0; j < kTube; ++j) {
      const double u = 2.0 * kPi * (i + 0.37 * j) / kAround, v = 2.0 * kPi * j / kTube;
      const glm::dvec3 centre(std::cos(u), 0.0, std::sin(u)), n = std::cos(v) * centre + glm::dvec3(0, std::sin(v), 0);
      m.indices.push_back(std::uint32_t(m.positions.size()));
      m.positions.push_back(glm::vec3(centre * 1.1 + 0.35 * n));
      m.normals.push_back(glm::vec3(n));
    }
  return m;
}

// Unlit coloured points strewn through the view and beyond it (those outside are dropped, as GL
// drops a point whose vertex is clipped), at every depth.
Mesh strewn_points(int material) {
  Mesh m = empty_mesh("strewn points", material);
  m.topology = Topology::Points;
  m.lit = false;
  for (std::uint32_t k = 0; k < 1600; ++k) {
    const std::uint32_t h = texel_hash(k, 7), g = texel_hash(k, 11);
    const double x = (h & 0xffff) / 65535.0, y = (h >> 16) / 65535.0, z = (g & 0xffff) / 65535.0;
    m.indices.push_back(k);
    m.positions.push_back(glm::vec3(-9.0 + 18.0 * x, -2.0 + 7.0 * y, 3.0 - 60.0 * z * z));
    m.normals.push_back(glm::vec3(0.0f));
    m.colors.push_back({float(x), float(0.3 + 0.7 * y), float(1.0 - z), 1.0f});
  }
  return m;
}

}  // namespace

// Points and lines as glTF gives them (modes 0-3), lit where they carry normals and unlit where
// not, with a solid sphere among them for depth to sort against.
Scene points_and_lines() {
  Scene s;
  s.name = "points-and-lines";
  s.materials = {material("wire", {0.9f, 0.7f, 0.3f}, 0.6f, 0.3f), material("grid", {0.4f, 0.8f, 0.5f}, 0.0f, 0.6f),
                 material("unlit", {1.0f, 1.0f, 1.0f}, 0.0f, 1.0f), material("dots", {0.3f, 0.6f, 0.9f}, 0.1f, 0.4f),
                 material("ball", {0.55f, 0.5f, 0.6f}, 0.0f, 0.5f)};
  s.meshes = {wire_sphere(40, 20, 0), floor_grid(1), spiral(2), torus_points(3), strewn_points(2), uv_sphere(32, 16, 4)};
  s.instances = {{0, glm::translate(glm::dmat4(1.0), glm::dvec3(-1.3, 0.1, -3.0))},
                 {1, glm::dmat4(1.0)},
                 {2, glm::dmat4(1.0)},
                 {3, glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(1.6, 0.2, -4.5)), 0.6, glm::dvec3(1, 0, 0.3))},
                 {4, glm::dmat4(1.0)},
                 {5, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, -0.4, -6.0)), glm::dvec3(0.8))}};
  s.cameras = {look_camera({0, 0.6, 3.0}, {0, -0.2, -4}, 55.0, 0.4, 100.0)};
  s.lights = {point_light({-2, 4, 2}, {1, 1, 1}, 40.0f), sun({0.3, -0.6, -0.7}, 0.6f)};
  return s;
}

}  // namespace pcphong::builtin
