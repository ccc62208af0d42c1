// Stage 1, transform: model space to clip space in float, as shaders/phong.vert does.
#pragma once
#include <glm/glm.hpp>

#include "core/view.h"

namespace pcphong {

// A vertex after the vertex shader: clip position plus the two varyings of phong.vert.
struct ClipVertex {
  glm::vec4 clip{0.0f};
  glm::vec3 normal{0.0f};    // eye space, not normalized (v_normal)
  glm::vec3 position{0.0f};  // eye space (v_position)
  bool made_by_clipper = false;  // the viewport transform differs for these (setup.cpp)
};

// Matrix times vector in float, columns accumulated left to right: (((c0 x + c1 y) + c2 z) + c3 w).
glm::vec4 multiply(const glm::mat4& m, const glm::vec4& v);
glm::vec3 multiply(const glm::mat3& m, const glm::vec3& v);

// Runs the vertex shader on one vertex.
ClipVertex transform_vertex(const DrawMatrices& d, const glm::vec3& position, const glm::vec3& normal);

}  // namespace pcphong
