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

namespace pcphong {

struct MeshArrays {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;       // one per position
  std::span<const std::uint32_t> indices;   // three per triangle
};

struct DrawItem {
  MeshArrays mesh;
  glm::dmat4 world{1.0};
  PhongMaterial material;
};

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
