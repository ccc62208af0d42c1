// The stability sweep's scenes (stability.h): each built here, none read from disk.
#include <cmath>
#include <limits>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "analysis/stability.h"
#include "scene/builtin_scenes.h"

namespace pcphong {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A camera at the origin looking down -Z.
Camera eye_camera(double znear, double zfar, double yfov_deg = 60.0) {
  Camera c;
  c.name = "eye";
  c.yfov = yfov_deg * kPi / 180.0;
  c.znear = znear;
  c.zfar = zfar;
  return c;
}

Scene base(const std::string& name, Camera camera) {
  Scene s;
  s.name = name;
  Material m;
  m.name = "m";
  m.base_color = {0.8f, 0.7f, 0.6f};
  m.metallic = 0.3f;
  m.roughness = 0.35f;
  m.double_sided = true;
  s.materials = {m};
  s.cameras = {camera};
  Light sun;
  sun.type = Light::Type::Directional;
  sun.direction = glm::normalize(glm::dvec3(0.3, -0.6, -0.5));
  Light lamp;
  lamp.type = Light::Type::Point;
  lamp.position = glm::dvec3(0.2, 0.5, -1.0);
  lamp.intensity = 2.0f;
  s.lights = {sun, lamp};
  return s;
}

// A quad from four corners with normals tilted differently at each, so interpolation shows.
void add_quad(Scene& s, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d, glm::dvec3 normal) {
  Mesh m;
  m.name = "quad";
  m.material = 0;
  const glm::dvec3 t = glm::normalize(b - a), u = glm::normalize(d - a);
  int k = 0;
  for (const glm::dvec3& p : {a, b, c, d}) {
    m.positions.push_back(glm::vec3(p));
    const double sx = (k == 1 || k == 2) ? 0.6 : -0.6, sy = (k >= 2) ? 0.6 : -0.6;
    m.normals.push_back(glm::vec3(glm::normalize(normal + sx * t + sy * u)));
    ++k;
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(m);
  s.instances.push_back({int(s.meshes.size()) - 1, glm::dmat4(1.0)});
}

// Triangles given in NDC-like terms: x, y in units of w, at eye depth w (camera eye_camera(.., 90°)
// so that x_clip = x_eye, y_clip = y_eye times the aspect).
Mesh clip_space_triangles(const std::vector<glm::dvec3>& ndc_w, double aspect) {
  Mesh m;
  m.name = "clip";
  m.material = 0;
  for (std::size_t i = 0; i < ndc_w.size(); ++i) {
    const double w = ndc_w[i].z;
    m.positions.push_back(glm::vec3(float(ndc_w[i].x * w * aspect), float(ndc_w[i].y * w), float(-w)));
    const double ph = 0.7 * double(i % 7);
    m.normals.push_back(glm::vec3(glm::normalize(glm::dvec3(std::sin(ph), std::cos(ph), 1.0))));
    m.indices.push_back(std::uint32_t(i));
  }
  return m;
}

Scene with_mesh(Scene s, Mesh m) {
  s.meshes.push_back(std::move(m));
  s.instances.push_back({int(s.meshes.size()) - 1, glm::dmat4(1.0)});
  return s;
}

Scene scaled(const std::string& builtin, double k) {
  Scene s = find_builtin_scene(builtin)->make();
  const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(k));
  for (Instance& i : s.instances) i.world = m * i.world;
  for (Camera& c : s.cameras) {
    c.world[3] = glm::dvec4(glm::dvec3(c.world[3]) * k, 1.0);
    c.znear *= k;
    if (c.zfar > 0) c.zfar *= k;
  }
  for (Light& l : s.lights) {
    l.position *= k;
    if (l.type != Light::Type::Directional) l.intensity *= float(k * k);  // keep 1/d^2 lighting the same
  }
  s.name = builtin + " x" + std::to_string(k);
  return s;
}

std::vector<StabilityCase> make_cases() {
  const double aspect = 320.0 / 240.0;
  std::vector<StabilityCase> c;
  c.push_back({"near-1e-6", "znear 1e-6: a floor and a wall from 2e-6 to 10 units", [] {
                 Scene s = base("near-1e-6", eye_camera(1e-6, 10.0));
                 add_quad(s, {-1, -0.2, -2e-6}, {1, -0.2, -2e-6}, {1, -0.2, -10}, {-1, -0.2, -10}, {0, 1, 0});
                 add_quad(s, {3e-6, -1, -2e-6}, {3e-6, -1, -10}, {3e-6, 1, -10}, {3e-6, 1, -2e-6}, {-1, 0, 0});
                 return s;
               }});
  c.push_back({"far-near-1e9", "znear 1e-3, zfar 1e6: a ground plane over the whole range", [] {
                 Scene s = base("far-near-1e9", eye_camera(1e-3, 1e6));
                 add_quad(s, {-1e5, -1, -2e-3}, {1e5, -1, -2e-3}, {1e5, -1, -9e5}, {-1e5, -1, -9e5}, {0, 1, 0});
                 return s;
               }});
  c.push_back({"infinite-far", "no far plane: a ground plane to 1e7 units", [] {
                 Scene s = base("infinite-far", eye_camera(0.01, 0.0));
                 add_quad(s, {-1e6, -1, 1}, {1e6, -1, 1}, {1e6, -1, -1e7}, {-1e6, -1, -1e7}, {0, 1, 0});
                 return s;
               }});
  c.push_back({"h-1e6", "a wall from 1e-5 to 1e3 units beside the eye: spans with h beyond 1e6", [] {
                 Scene s = base("h-1e6", eye_camera(5e-6, 2e3));
                 add_quad(s, {1e-5, -100, -1e-5}, {1e-5, -100, -1e3}, {1e-5, 100, -1e3}, {1e-5, 100, -1e-5}, {-1, 0, 0});
                 return s;
               }});
  c.push_back({"corridor-horizon", "a 2-unit corridor 1e5 units long, infinite far plane", [] {
                 Scene s = base("corridor-horizon", eye_camera(0.01, 0.0, 70.0));
                 const double L = 1e5;
                 add_quad(s, {-1, -1, 0}, {-1, -1, -L}, {-1, 1, -L}, {-1, 1, 0}, {1, 0, 0});
                 add_quad(s, {1, -1, -L}, {1, -1, 0}, {1, 1, 0}, {1, 1, -L}, {-1, 0, 0});
                 add_quad(s, {-1, -1, -L}, {-1, -1, 0}, {1, -1, 0}, {1, -1, -L}, {0, 1, 0});
                 return s;
               }});
  c.push_back({"clip-3e4w", "300 triangles with vertices at up to +-3e4 w, w in [0.2, 16] (dEQP)", [aspect] {
                 std::mt19937 rng(17);
                 std::uniform_real_distribution<double> big(-3e4, 3e4), small(-1.5, 1.5), w(0.2, 16.0), pick(0, 1);
                 std::vector<glm::dvec3> v;
                 for (int i = 0; i < 900; ++i) {
                   const bool far_out = pick(rng) < 0.3;
                   v.push_back({far_out ? big(rng) : small(rng), far_out ? big(rng) : small(rng), w(rng)});
                 }
                 return with_mesh(base("clip-3e4w", eye_camera(0.1, 100.0, 90.0)), clip_space_triangles(v, aspect));
               }});
  c.push_back({"clip-edges-0.01", "edges 0.01 inside and outside each side plane, one to three vertices out", [aspect] {
                 std::vector<glm::dvec3> v;
                 for (double e : {-0.01, 0.01})
                   for (int side = 0; side < 4; ++side) {
                     const double edge = 1.0 + e;
                     auto at = [&](double along, double across, double w) {
                       return side == 0 ? glm::dvec3(across, along, w) : side == 1 ? glm::dvec3(-across, along, w)
                            : side == 2 ? glm::dvec3(along, across, w) : glm::dvec3(along, -across, w);
                     };
                     v.push_back(at(-0.8, edge, 2.0));
                     v.push_back(at(0.8, edge, 3.0));
                     v.push_back(at(0.1, 0.2, 2.5));
                     v.push_back(at(-0.5, 1.6, 1.5));  // one vertex out
                     v.push_back(at(0.5, 1.4, 4.0));   // two out
                     v.push_back(at(0.0, 0.5, 2.0));
                     v.push_back(at(-0.9, 2.0, 1.0));  // three out, the triangle crosses
                     v.push_back(at(0.9, 2.5, 8.0));
                     v.push_back(at(0.0, -2.0, 3.0));
                   }
                 return with_mesh(base("clip-edges-0.01", eye_camera(0.1, 100.0, 90.0)), clip_space_triangles(v, aspect));
               }});
  c.push_back({"eye-plane", "a vertex exactly on the eye plane (w = 0) and one just behind it", [] {
                 Scene s = base("eye-plane", eye_camera(0.05, 50.0, 70.0));
                 Mesh m;
                 m.material = 0;
                 m.positions = {{0.3f, -0.4f, 0.0f}, {1.0f, -0.5f, -3.0f}, {-1.0f, -0.6f, -3.0f},
                                {-0.3f, 0.4f, 1e-6f}, {-1.0f, 0.5f, -2.0f}, {1.0f, 0.6f, -4.0f}};
                 m.normals = {{0, 1, 0.3f}, {0.3f, 1, 0}, {-0.3f, 1, 0}, {0, -1, 0.3f}, {-0.2f, -1, 0}, {0.2f, -1, 0.1f}};
                 for (glm::vec3& n : m.normals) n = glm::normalize(n);
                 m.indices = {0, 1, 2, 3, 4, 5};
                 return with_mesh(s, m);
               }});
  c.push_back({"viewport-offcentre", "the spheres scene in a 160x120 viewport at (100, 60)",
               [] { return find_builtin_scene("spheres")->make(); }, {320, 240}, {100, 60, 160, 120}});
  c.push_back({"viewport-small", "the nearplane scene in a 7x5 viewport at (3, 2) of 16x12",
               [] { return find_builtin_scene("nearplane")->make(); }, {16, 12}, {3, 2, 7, 5}});
  c.push_back({"slivers", "zero-area triangles and slivers 1e-3 and 0.3 pixels wide", [aspect] {
                 std::vector<glm::dvec3> v;
                 for (int i = 0; i < 40; ++i) {
                   const double y = -0.9 + 0.045 * i, w = 1.0 + 0.1 * i;
                   v.push_back({-0.9, y, w});
                   v.push_back({0.9, y + 0.3, w});
                   // collinear (zero area), 1e-3 px off the line, or 0.3 px off: slivers that still cover centres
                   v.push_back({0.0, y + 0.15 + (i % 3 == 0 ? 0.0 : i % 3 == 1 ? 1e-5 : 3e-3), w});
                 }
                 return with_mesh(base("slivers", eye_camera(0.1, 100.0, 90.0)), clip_space_triangles(v, aspect));
               }});
  c.push_back({"subpixel", "3000 triangles of 0.1 to 0.5 pixels", [aspect] {
                 std::mt19937 rng(23);
                 std::uniform_real_distribution<double> pos(-0.95, 0.95), d(0.1 / 120.0, 0.5 / 120.0), w(1.0, 5.0);
                 std::vector<glm::dvec3> v;
                 for (int i = 0; i < 3000; ++i) {
                   const double x = pos(rng), y = pos(rng), z = w(rng);
                   v.push_back({x, y, z});
                   v.push_back({x + d(rng), y, z});
                   v.push_back({x, y + d(rng), z});
                 }
                 return with_mesh(base("subpixel", eye_camera(0.1, 100.0, 90.0)), clip_space_triangles(v, aspect));
               }});
  c.push_back({"huge-triangles", "triangles 100 times larger than the viewport", [aspect] {
                 std::vector<glm::dvec3> v = {{-100, -100, 2}, {100, -90, 3}, {-90, 100, 4}, {100, 100, 6}, {-100, 80, 5}, {90, -100, 3.5}};
                 return with_mesh(base("huge-triangles", eye_camera(0.1, 100.0, 90.0)), clip_space_triangles(v, aspect));
               }});
  c.push_back({"scale-1e-4", "the nearplane scene scaled to 1e-4 units", [] { return scaled("nearplane", 1e-4); }});
  c.push_back({"scale-1e6", "the nearplane scene scaled to 1e6 units", [] { return scaled("nearplane", 1e6); }});
  c.push_back({"bad-normals", "zero-length and NaN normals on some vertices", [] {
                 Scene s = find_builtin_scene("spheres")->make();
                 const float nan = std::numeric_limits<float>::quiet_NaN();
                 for (std::size_t i = 0; i < s.meshes[0].normals.size(); i += 7) s.meshes[0].normals[i] = glm::vec3(0.0f);
                 for (std::size_t i = 3; i < s.meshes[1].normals.size(); i += 11) s.meshes[1].normals[i] = glm::vec3(nan);
                 s.name = "bad-normals";
                 return s;
               }});
  c.push_back({"nan-positions", "NaN and Inf positions on some vertices: their triangles are discarded", [] {
                 Scene s = find_builtin_scene("spheres")->make();
                 const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
                 for (std::size_t i = 5; i < s.meshes[2].positions.size(); i += 13) s.meshes[2].positions[i] = glm::vec3(nan, 0, 0);
                 for (std::size_t i = 2; i < s.meshes[3].positions.size(); i += 17) s.meshes[3].positions[i].y = inf;
                 s.name = "nan-positions";
                 return s;
               }});
  return c;
}

}  // namespace

const std::vector<StabilityCase>& stability_cases() {
  static const std::vector<StabilityCase> cases = make_cases();
  return cases;
}

}  // namespace pcphong
