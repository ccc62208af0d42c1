// The pieces the built-in scenes are made of (builtin_parts.cpp), and the scene makers outside
// builtin_scenes.cpp: the textured ones (builtin_textured.cpp) and points and lines
// (builtin_points_lines.cpp).
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "core/scene.h"
#include "scene/mipmap.h"

namespace pcphong::builtin {

constexpr double kPi = 3.14159265358979323846;

using NormalFn = std::function<glm::dvec3(const glm::dvec3& position)>;

// A grid of nu x nv quads spanning origin + [0,1]u + [0,1]v, normals from `normal`, wound so that
// the face normal is cross(u, v).
void add_grid(Mesh& m, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v, int nu, int nv, const NormalFn& normal);
Mesh uv_sphere(int slices, int stacks, int material);
// uv_sphere with each vertex at radius(theta, phi) along its direction, normals the surface's.
Mesh displaced_sphere(int slices, int stacks, int material, const std::function<double(double, double)>& radius);
Camera look_camera(glm::dvec3 eye, glm::dvec3 target, double yfov_deg, double znear, double zfar,
                   glm::dvec3 up = glm::dvec3(0, 1, 0));
Light point_light(glm::dvec3 p, glm::vec3 color, float intensity);
Light sun(glm::dvec3 direction, float intensity);
Material material(const std::string& name, glm::vec3 base, float metallic, float roughness, bool two_sided = false);
Mesh empty_mesh(const std::string& name, int material);
// A small integer hash, for texel noise that every platform computes alike.
std::uint32_t texel_hash(std::uint32_t x, std::uint32_t y);

// An RGBA8 image of `size` x `size` texels, texel (x, y) from `texel`, with its mip chain.
template <class Texel>
TextureImage procedural_image(const std::string& name, int width, int height, const Texel& texel) {
  std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::u8vec4 c = texel(x, y);
      std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
    }
  return mip_chain(name, width, height, std::move(rgba));
}

Scene checker();
Scene alpha_mask();
Scene textured_corridor();
Scene alpha_blend();
Scene vertex_colours();
Scene normal_mapped();
Scene points_and_lines();

}  // namespace pcphong::builtin
