#include "scene/builtin_scenes.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin_parts.h"

namespace pcphong {
using namespace builtin;
namespace {

// Walls of large panels down a 120-unit tunnel: spans with far ends 30x deeper than near ones.
Scene corridor() {
  Scene s;
  s.name = "corridor";
  s.materials = {material("wall", {0.75f, 0.7f, 0.6f}, 0.0f, 0.45f), material("floor", {0.4f, 0.45f, 0.6f}, 0.3f, 0.35f)};
  const double w = 2.0, h = 3.0, len = 120.0;
  auto wavy = [](glm::dvec3 inward, glm::dvec3 across) {
    return [=](const glm::dvec3& p) { return inward + 0.45 * std::sin(0.9 * p.z) * across; };
  };
  Mesh walls = empty_mesh("walls", 0), floor = empty_mesh("floor", 1);
  add_grid(walls, {-w, 0, 0}, {0, 0, -len}, {0, h, 0}, 12, 1, wavy({1, 0, 0}, {0, 1, 0}));
  add_grid(walls, {w, 0, -len}, {0, 0, len}, {0, h, 0}, 12, 1, wavy({-1, 0, 0}, {0, 1, 0}));
  add_grid(walls, {-w, h, 0}, {0, 0, -len}, {2 * w, 0, 0}, 12, 1, wavy({0, -1, 0}, {1, 0, 0}));
  add_grid(floor, {-w, 0, -len}, {0, 0, len}, {2 * w, 0, 0}, 12, 1, wavy({0, 1, 0}, {1, 0, 0}));
  s.meshes = {walls, floor};
  s.instances = {{0, glm::dmat4(1.0)}, {1, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.3, 1.4, -0.5}, {0.0, 1.3, -60.0}, 60.0, 0.1, 200.0)};
  s.lights = {point_light({0, 2.6, -6}, {1.0f, 0.9f, 0.8f}, 8.0f), point_light({0, 2.6, -25}, {0.8f, 0.9f, 1.0f}, 30.0f),
              sun({0.2, -0.3, -1.0}, 0.25f)};
  return s;
}

// A ground plane running to the horizon under an infinite far plane, with the sun ahead.
Scene horizon() {
  Scene s;
  s.name = "horizon";
  s.materials = {material("ground", {0.35f, 0.55f, 0.3f}, 0.1f, 0.3f)};
  Mesh ground = empty_mesh("ground", 0);
  add_grid(ground, {-400, 0, 10}, {800, 0, 0}, {0, 0, -2010}, 8, 40,
           [](const glm::dvec3& p) { return glm::dvec3(0.4 * std::sin(0.07 * p.x + 0.013 * p.z), 1.0, 0.4 * std::cos(0.031 * p.z)); });
  s.meshes = {ground};
  s.instances = {{0, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0, 1.8, 0}, {0, 0.9, -40}, 50.0, 0.1, 0.0)};
  // High sun ahead: its mirror direction points back at the camera, so the far ground glints.
  s.lights = {sun({0.2, -0.6, 0.8}, 1.0f)};
  return s;
}

// A field of smooth spheres, metals and dielectrics of varying roughness, lit by two points.
Scene spheres() {
  Scene s;
  s.name = "spheres";
  for (int k = 0; k < 4; ++k) {
    s.materials.push_back(material("metal" + std::to_string(k), {0.9f, 0.7f - 0.1f * k, 0.3f + 0.15f * k}, 1.0f, 0.25f + 0.15f * k));
    s.materials.push_back(material("plastic" + std::to_string(k), {0.2f + 0.2f * k, 0.3f, 0.8f - 0.15f * k}, 0.0f, 0.3f + 0.15f * k));
  }
  for (int m = 0; m < 8; ++m) s.meshes.push_back(uv_sphere(32, 16, m));
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 5; ++col) {
      const glm::dmat4 world = glm::translate(glm::dmat4(1.0), glm::dvec3(2.6 * (col - 2), 0.0, -3.0 * row));
      s.instances.push_back({(row * 5 + col) % 8, world});
    }
  s.cameras = {look_camera({0, 3.5, 6.5}, {0, -0.5, -4.5}, 55.0, 0.5, 60.0)};
  s.lights = {point_light({-4, 6, 4}, {1, 1, 1}, 60.0f), point_light({6, 3, -6}, {1.0f, 0.8f, 0.6f}, 40.0f)};
  return s;
}

// One quad, two triangles: a wall seen at a grazing angle, so that every scanline crosses it from
// the far end (left, near the vanishing point) to the near end (right) -- the largest h per span
// from the fewest vertices -- with corner normals 80 degrees apart so the interpolation error shows.
Scene grazing() {
  Scene s;
  s.name = "grazing";
  s.materials = {material("plate", {0.8f, 0.8f, 0.85f}, 0.5f, 0.3f, true)};
  Mesh quad = empty_mesh("wall", 0);
  quad.positions = {{1.5f, -1, 2}, {1.5f, -1, -200}, {1.5f, 4, -200}, {1.5f, 4, 2}};
  quad.normals = {glm::normalize(glm::vec3(-1, -0.8f, 0.5f)), glm::normalize(glm::vec3(-1, -0.6f, -0.6f)),
                  glm::normalize(glm::vec3(-1, 0.6f, -0.6f)), glm::normalize(glm::vec3(-1, 0.8f, 0.5f))};
  quad.indices = {0, 2, 1, 0, 3, 2};  // facing -x, towards the camera
  s.meshes = {quad};
  s.instances = {{0, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.2, 1.4, 3}, {1.0, 1.3, -30}, 55.0, 0.05, 400.0)};
  s.lights = {point_light({0.5, 2.5, -3}, {1, 1, 1}, 12.0f), sun({0.6, -0.5, -0.6}, 0.6f)};
  return s;
}

// Smooth-normal boxes that pass beside and behind the eye: triangles cut by the near plane and
// by the side planes, with vertices behind the camera.
Scene nearplane() {
  Scene s;
  s.name = "nearplane";
  s.materials = {material("box", {0.85f, 0.45f, 0.3f}, 0.0f, 0.35f, true), material("floor", {0.5f, 0.5f, 0.55f}, 0.2f, 0.4f)};
  Mesh box = empty_mesh("box", 0);
  const glm::dvec3 c[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  for (const glm::dvec3& p : c) {
    box.positions.push_back(glm::vec3(p));
    box.normals.push_back(glm::vec3(glm::normalize(p)));
  }
  box.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  Mesh floor = empty_mesh("floor", 1);
  add_grid(floor, {-20, 0, 20}, {40, 0, 0}, {0, 0, -40}, 2, 2,
           [](const glm::dvec3& p) { return glm::dvec3(0.3 * std::sin(0.3 * p.x), 1.0, 0.3 * std::sin(0.25 * p.z)); });
  s.meshes = {box, floor};
  auto place = [](glm::dvec3 t, glm::dvec3 scale) { return glm::scale(glm::translate(glm::dmat4(1.0), t), scale); };
  s.instances = {{0, place({1.2, 1.0, 0.0}, {0.8, 1.0, 4.0})}, {0, place({-1.6, 1.5, -2.0}, {0.7, 1.5, 3.5})},
                 {0, place({0.0, 0.4, -6.0}, {1.5, 0.4, 1.5})}, {0, place({0.2, 2.6, 0.5}, {3.0, 0.1, 3.0})},
                 {1, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0, 1.2, 1.5}, {0.1, 1.0, -5}, 70.0, 0.3, 100.0)};
  s.lights = {point_light({0, 2.2, -1}, {1, 1, 1}, 6.0f), sun({0.3, -1.0, -0.4}, 0.4f)};
  return s;
}

// A finely tessellated sphere: most triangles cover a pixel or less.
Scene tiny() {
  Scene s;
  s.name = "tiny";
  s.materials = {material("fine", {0.7f, 0.75f, 0.9f}, 0.2f, 0.35f)};
  s.meshes = {uv_sphere(320, 160, 0)};
  s.instances = {{0, glm::dmat4(1.0)},
                 {0, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(2.2, -0.6, -3.0)), glm::dvec3(0.4))},
                 {0, glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(-2.0, 0.8, -6.0)), glm::dvec3(0.25))}};
  s.cameras = {look_camera({0, 0, 4.5}, {0, 0, 0}, 40.0, 0.5, 30.0)};
  s.lights = {point_light({3, 4, 5}, {1, 1, 1}, 50.0f)};
  return s;
}

// A closed, bumpy mesh of 98,400 triangles seen close up, with two layers inside it drawn first
// (back to front): every layer's near side passes the depth test, so a pixel is drawn 2-3 times,
// in spans of a few pixels -- the shape of a scanned or CAD model's frame (issue 30).
Scene shells() {
  Scene s;
  s.name = "shells";
  s.materials = {material("core", {0.9f, 0.3f, 0.2f}, 0.0f, 0.5f), material("mantle", {0.3f, 0.8f, 0.4f}, 0.5f, 0.4f),
                 material("skin", {0.75f, 0.65f, 0.55f}, 0.1f, 0.35f)};
  for (int k = 0; k < 3; ++k) {
    const double r = 0.7 + 0.15 * k;
    s.meshes.push_back(displaced_sphere(400, 42, k, [r, k](double th, double ph) {
      return r * (1.0 + 0.05 * std::sin(9.0 * th + k) * std::cos(7.0 * ph) + 0.02 * std::sin(23.0 * th + 3.0 * ph));
    }));
  }
  s.instances = {{0, glm::dmat4(1.0)}, {1, glm::dmat4(1.0)}, {2, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.35, 0.45, 2.1}, {0, 0, 0}, 50.0, 0.5, 10.0)};
  s.lights = {point_light({2, 3, 3}, {1.0f, 0.95f, 0.9f}, 9.0f), sun({-0.5, -0.3, -1.0}, 0.35f)};
  return s;
}
}  // namespace

Scene sphere_of_triangles(int triangles) {
  // uv_sphere(slices, stacks) has 2 slices (stacks - 1) triangles; slices about twice the stacks.
  const int rings = std::max(1, int(std::lround(std::sqrt(double(triangles) / 4.0))));  // stacks - 1
  const int slices = std::max(3, int(std::lround(double(triangles) / (2.0 * rings))));
  Scene s;
  s.name = "sphere-" + std::to_string(triangles);
  s.materials = {material("plastic", {0.7f, 0.5f, 0.3f}, 0.0f, 0.4f)};
  s.meshes = {uv_sphere(slices, rings + 1, 0)};
  s.instances = {{0, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0, 0, 2.6}, {0, 0, 0}, 50.0, 0.5, 10.0)};
  s.lights = {point_light({3, 4, 5}, {1, 1, 1}, 50.0f)};
  return s;
}

const std::vector<BuiltinScene>& builtin_scenes() {
  static const std::vector<BuiltinScene> all = {
      {"corridor", "a 120-unit tunnel of large wall panels, point lights along it", corridor},
      {"horizon", "a ground plane to the horizon, infinite far plane, sun ahead", horizon},
      {"spheres", "20 smooth spheres, metals and plastics, specular highlights", spheres},
      {"grazing", "one wall quad at a grazing angle: spans with h in the hundreds", grazing},
      {"nearplane", "smooth boxes crossing the near and side planes", nearplane},
      {"tiny", "a 102,400-triangle sphere: triangles of a pixel or less", tiny},
      {"shells", "a bumpy 98,400-triangle mesh close up, two layers inside drawn first: overdraw 2.3x, spans of 3-4 pixels (by name, not in 'builtin')",
       shells, false},
      {"checker", "a mip-mapped checkerboard floor to the horizon (sRGB, trilinear)", checker},
      {"vertex-colours", "two spheres coloured by their vertices (COLOR_0)", vertex_colours},
      {"textured-corridor", "a tunnel of metallic-roughness, occlusion and emissive textures (by name, not in 'builtin')",
       textured_corridor, false},
      {"alpha-mask", "a perforated screen (alphaMode MASK) before a sphere (by name, not in 'builtin')", alpha_mask,
       false},
      {"alpha-blend", "two panes of tinted glass (alphaMode BLEND) before a sphere (by name, not in 'builtin')",
       alpha_blend, false},
      {"normal-mapped", "a dimpled sphere and grooved floor tiles (normal textures with tangents; by name, not in 'builtin')",
       normal_mapped, false},
      {"points-and-lines", "lit and unlit points and lines, clipped, among a sphere (by name, not in 'builtin')",
       points_and_lines, false},
  };
  return all;
}

const BuiltinScene* find_builtin_scene(const std::string& name) {
  for (const BuiltinScene& b : builtin_scenes())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace pcphong