// The one scene description every renderer draws: the glTF loader and the built-in scene
// generators produce it, the CPU renderer and the Mesa reference consume it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pcphong {

// One triangle list with one material (a glTF primitive of mode 4, or a strip/fan converted).
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // one per position, unit length (flat ones when the file had none)
  std::vector<std::uint32_t> indices;  // three per triangle
  int material = -1;                   // index into Scene::materials; -1 = the default material
};

// A mesh placed in the world. A negative determinant mirrors it and flips its winding.
struct Instance {
  int mesh = 0;
  glm::dmat4 world{1.0};
};

// glTF metallic-roughness factors; lighting.h maps them to Phong coefficients.
struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};
  float metallic = 1.0f;   // glTF defaults
  float roughness = 1.0f;
  bool double_sided = false;
};

// KHR_lights_punctual, in world space.
struct Light {
  enum class Type { Directional, Point, Spot };
  Type type = Type::Directional;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;         // candela (point, spot) or lux (directional), as in glTF
  glm::dvec3 position{0.0};       // point, spot
  glm::dvec3 direction{0, 0, -1}; // directional, spot: the direction the light travels
  float range = 0.0f;             // 0 = infinite
  float inner_cone = 0.0f;        // radians, spot only
  float outer_cone = 0.785398163f;
};

struct Camera {
  enum class Projection { Perspective, Orthographic };
  std::string name;
  Projection projection = Projection::Perspective;
  double yfov = 0.785398163;  // radians
  double aspect = 0.0;        // 0 = use the viewport's aspect
  double znear = 0.1;
  double zfar = 0.0;          // 0 = infinite far plane (glTF: zfar absent)
  double xmag = 1.0, ymag = 1.0;  // orthographic half extents
  glm::dmat4 world{1.0};      // camera to world; the camera looks down its -Z
};

struct Bounds {
  glm::dvec3 min{0.0}, max{0.0};
  bool empty = true;
  void add(const glm::dvec3& p);
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Instance> instances;
  std::vector<Material> materials;
  std::vector<Light> lights;   // empty: renderers use default_lights()
  std::vector<Camera> cameras; // empty: renderers frame the bounding box (view.h)
  std::vector<std::string> warnings;  // one line each, shown once by the CLI
};

}  // namespace pcphong
