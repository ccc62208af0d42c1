#include "scene/builtin_parts.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace pcphong::builtin {

// A grid of nu x nv quads spanning origin + [0,1]u + [0,1]v, normals from `normal`, wound so that
// the face normal is cross(u, v).
void add_grid(Mesh& m, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v, int nu, int nv, const NormalFn& normal) {
  const std::uint32_t base = std::uint32_t(m.positions.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const glm::dvec3 p = origin + u * (double(i) / nu) + v * (double(j) / nv);
      m.positions.push_back(glm::vec3(p));
      m.normals.push_back(glm::vec3(glm::normalize(normal(p))));
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = base + std::uint32_t(j * (nu + 1) + i), b = a + 1, c = a + std::uint32_t(nu + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
}

Mesh uv_sphere(int slices, int stacks, int material) {
  Mesh m;
  m.name = "sphere";
  m.material = material;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double th = kPi * j / stacks, ph = 2.0 * kPi * i / slices;
      const glm::dvec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(glm::vec3(n));
      m.normals.push_back(glm::vec3(n));
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = std::uint32_t(j * (slices + 1) + i), b = a + 1, c = a + std::uint32_t(slices + 1), d = c + 1;
      if (j != 0) m.indices.insert(m.indices.end(), {a, c, b});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

// The unit sphere displaced along its radius by `radius(theta, phi)` (theta from the +y pole, phi
// around it, as uv_sphere's), normals from the surface's tangents by central differences, so that
// they are the displaced surface's and the shading varies as on a real scanned or sculpted mesh.
Mesh displaced_sphere(int slices, int stacks, int material, const std::function<double(double, double)>& radius) {
  Mesh m = uv_sphere(slices, stacks, material);
  m.name = "shell";
  auto at = [&](double th, double ph) {
    const glm::dvec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
    return radius(th, ph) * n;
  };
  const double e = 1e-5;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double th = kPi * j / stacks, ph = 2.0 * kPi * i / slices;
      const std::size_t k = std::size_t(j * (slices + 1) + i);
      const glm::dvec3 p = at(th, ph);
      m.positions[k] = glm::vec3(p);
      // At the poles the tangents degenerate: the undisplaced normal there is the pole's.
      if (j == 0 || j == stacks) continue;
      const glm::dvec3 d_th = at(th + e, ph) - at(th - e, ph), d_ph = at(th, ph + e) - at(th, ph - e);
      m.normals[k] = glm::vec3(glm::normalize(glm::cross(d_th, d_ph)));
    }
  return m;
}

Camera look_camera(glm::dvec3 eye, glm::dvec3 target, double yfov_deg, double znear, double zfar, glm::dvec3 up) {
  Camera c;
  c.name = "main";
  c.yfov = yfov_deg * kPi / 180.0;
  c.znear = znear;
  c.zfar = zfar;
  c.world = glm::inverse(glm::lookAt(eye, target, up));
  return c;
}

Light point_light(glm::dvec3 p, glm::vec3 color, float intensity) {
  Light l;
  l.type = Light::Type::Point;
  l.position = p;
  l.color = color;
  l.intensity = intensity;
  return l;
}

Light sun(glm::dvec3 direction, float intensity) {
  Light l;
  l.type = Light::Type::Directional;
  l.direction = glm::normalize(direction);
  l.intensity = intensity;
  return l;
}

Material material(const std::string& name, glm::vec3 base, float metallic, float roughness, bool two_sided) {
  Material m;
  m.name = name;
  m.base_color = base;
  m.metallic = metallic;
  m.roughness = roughness;
  m.double_sided = two_sided;
  return m;
}

Mesh empty_mesh(const std::string& name, int material) {
  Mesh m;
  m.name = name;
  m.material = material;
  return m;
}

std::uint32_t texel_hash(std::uint32_t x, std::uint32_t y) {
  std::uint32_t h = x * 0x27d4eb2du ^ (y + 0x9e3779b9u) * 0x165667b1u;
  h ^= h >> 15, h *= 0x2c1b3c6du, h ^= h >> 12;
  return h;
}

}  // namespace pcphong::builtin
