// What the CPU pipeline draws: a scene resolved for one view. Mesh arrays are borrowed, not copied;
// per instance its world matrix and Phong material; the lights in eye space. Built from a Scene
// (draw_list, below) or from a plug-in ABI scene (cpu/cpu_plugin.cpp), so that the built-in
// renderer's C++ path and its registration through include/pcphong/renderer_plugin.h draw the same.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/lighting.h"
#include "core/scene.h"
#include "core/view.h"
#include "cpu/texture_sample.h"
#include "cpu/transform.h"

namespace pcphong {

struct MeshArrays {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;       // one per position
  Topology topology = Topology::Triangles;
  std::span<const std::uint32_t> indices;   // vertices_per_primitive(topology) per primitive
  // With material inputs: the two sets of texture coordinates the material's textures read and
  // the colours, one per position, or empty ((0, 0) and white).
  std::span<const glm::vec2> texcoords[2];
  std::span<const glm::vec4> colors;
  // Where the draw reads a normal texture: the tangents in eye space, as phong.vert computes
  // them (eye_tangents), one per position; else empty ((0, 0, 0, 1)).
  std::span<const glm::vec4> tangents;
};

struct DrawItem {
  MeshArrays mesh;
  glm::dmat4 world{1.0};
  PhongMaterial material;
  bool inputs = false;          // drawn with per-pixel material inputs (uses_material_inputs)
  MaterialInputs material_inputs;
  TextureView textures[kTextureSlots];  // each slot's levels (MaterialInputs::textures); none: not read
  std::vector<glm::vec4> eye_tangents;  // what mesh.tangents shows, where the draw reads a normal texture
  bool white_vertices = true;  // every vertex colour (1, 1, 1, 1), as without COLOR_0 (UsedVaryings::colour)
};

// Whether every colour is (1, 1, 1, 1) (DrawItem::white_vertices; none: true).
bool all_white(std::span<const glm::vec4> colors);

// vec4(mat3(model_view) * t.xyz, t.w) for each tangent, in float as phong.vert computes it: the
// tangent a normal texture reads turns with the surface, by the model-view matrix.
std::vector<glm::vec4> eye_tangents(const glm::mat4& model_view, std::span<const glm::vec4> tangents);

// Vertex i's material-input varyings: texture coordinates and colour, or their defaults.
template <class T>
InputVaryingsT<T> input_varyings(const MeshArrays& mesh, std::uint32_t i) {
  const glm::vec2 uv0 = i < mesh.texcoords[0].size() ? mesh.texcoords[0][i] : glm::vec2(0.0f);
  const glm::vec2 uv1 = i < mesh.texcoords[1].size() ? mesh.texcoords[1][i] : glm::vec2(0.0f);
  const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1.0f);
  const glm::vec4 t = i < mesh.tangents.size() ? mesh.tangents[i] : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  return {{T(uv0.x), T(uv0.y), T(uv1.x), T(uv1.y), T(c.r), T(c.g), T(c.b), T(c.a), T(t.x), T(t.y), T(t.z), T(t.w), T(0), T(0)}};
}

struct DrawList {
  View view;                    // the framebuffer, viewport and matrices (draw_matrices_as)
  bool orthographic = false;
  std::vector<DrawItem> items;  // one per instance, in draw order
  std::vector<EyeLight> lights;
};

DrawList draw_list(const Scene& scene, const View& view);

// An item's matrices for its view, as the vertex shader receives them (float) or in double.
template <class T>
DrawMatricesT<T> item_matrices(const DrawList& list, const DrawItem& item) {
  return draw_matrices_as<T>(list.view, Instance{0, item.world});
}

}  // namespace pcphong
