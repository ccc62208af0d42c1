// The one scene description every renderer draws: the glTF loader and the built-in scene
// generators produce it, the CPU renderer and the Mesa reference consume it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pcphong {

// What a mesh's indices list (glTF 2.0 spec. 3.7.2.1): strips, fans and loops are converted to
// lists by the loader.
enum class Topology { Triangles, Lines, Points };
constexpr int vertices_per_primitive(Topology t) { return t == Topology::Triangles ? 3 : t == Topology::Lines ? 2 : 1; }

// One primitive list with one material (a glTF primitive; strips, fans and loops converted).
struct Mesh {
  std::string name;
  Topology topology = Topology::Triangles;
  std::vector<glm::vec3> positions;
  // One per position, unit length: flat ones for triangles the file gave none; zeros for points
  // and lines without NORMAL, which are drawn unlit (`lit` false).
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // vertices_per_primitive(topology) per primitive
  // False for points and lines without NORMAL: their colour is the base colour, unlit, as the
  // Khronos sample PrimitiveModeNormalsTest asks (glTF gives them nothing to light them with).
  bool lit = true;
  int material = -1;                   // index into Scene::materials; -1 = the default material
  // Optional, one per position where not empty: glTF TEXCOORD_0 and TEXCOORD_1 (KHR_texture_transform
  // already applied, in double, by the loader), and COLOR_0 as linear RGBA in [0, 1].
  std::vector<glm::vec2> texcoords[2];
  std::vector<glm::vec4> colors;
  // Optional, one per position: glTF TANGENT, xyz unit and w = +-1 the bitangent's sign (glTF 2.0
  // spec. 3.7.2.1). Read by a normal texture only; ignored (cleared) where the file has no NORMAL.
  std::vector<glm::vec4> tangents;
};

// A mesh placed in the world. A negative determinant mirrors it and flips its winding.
struct Instance {
  int mesh = 0;
  glm::dmat4 world{1.0};
};

// A texture a material reads: Scene::textures[texture], at the mesh's TEXCOORD_<texcoord>.
struct TextureRef {
  int texture = -1;  // -1: none
  int texcoord = 0;  // 0 or 1
};

// glTF metallic-roughness factors; lighting.h maps them to Phong coefficients.
struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};
  float metallic = 1.0f;   // glTF defaults
  float roughness = 1.0f;
  bool double_sided = false;
  float base_alpha = 1.0f;         // baseColorFactor's alpha
  TextureRef base_color_texture;  // sRGB (glTF 2.0 spec. 3.9.2)
  // Linear; roughness in G, metallic in B, each times its factor (glTF 2.0 spec. 3.9.2).
  TextureRef metallic_roughness_texture;
  // Linear, R: the ambient term is scaled by 1 + strength (R - 1) (glTF 2.0 spec. 3.9.3).
  TextureRef occlusion_texture;
  float occlusion_strength = 1.0f;
  // emissiveFactor times KHR_materials_emissive_strength, and its sRGB texture (spec. 3.9.3).
  glm::vec3 emissive{0.0f};
  TextureRef emissive_texture;
  // Linear, a tangent-space normal (glTF 2.0 spec. 3.9.3): n = normalize((2 texel.rgb - 1) *
  // (scale, scale, 1)), turned by the tangent frame. Drawn where the mesh has TANGENT.
  TextureRef normal_texture;
  float normal_scale = 1.0f;
  // glTF 2.0 spec. 3.9.4: MASK discards a pixel whose alpha (base colour's) is below the cutoff,
  // and draws the others opaque; BLEND blends the lit colour over what is drawn, in draw order.
  enum class AlphaMode { Opaque, Mask, Blend };
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
};

// Sampler state, as glTF and GL name it (GL 4.6 core spec. 8.14).
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };
enum class MipFilter { None, Nearest, Linear };  // GL_*_MIPMAP_*; None: the base level only
struct Sampler {
  Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;  // glTF defaults
  Filter mag = Filter::Linear, min = Filter::Linear;
  MipFilter mip = MipFilter::Linear;
};

// An RGBA8 image with the mip chain pcphong builds for it (scene/mipmap.h), down to 1x1, which
// every renderer samples as it is: the Mesa reference uploads each level instead of calling
// glGenerateMipmap, so both sides read the same texels (MESA-TEXTURES.md, section 6). Rows are
// stored as the file stores them, top first: GL takes the first row as t = 0, which is where
// glTF's uv (origin top left) puts it.
struct MipLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};
struct TextureImage {
  std::string name;  // the file or "image N", for messages
  std::vector<MipLevel> levels;
  // The file's bytes (PNG or JPEG) until decode_scene_images (io/texture_files.h) turns them into
  // levels; an image without levels is not sampled.
  std::vector<std::uint8_t> encoded;
};

// glTF texture: an image and how it is sampled.
struct Texture {
  int image = 0;
  Sampler sampler;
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
  std::vector<TextureImage> images;
  std::vector<Texture> textures;
  std::vector<Light> lights;   // empty: renderers use default_lights()
  std::vector<Camera> cameras; // empty: renderers frame the bounding box (view.h)
  std::vector<std::string> warnings;  // one line each, shown once by the CLI
};

}  // namespace pcphong
