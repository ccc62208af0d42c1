// Stage 1, transform: model space to clip space, as shaders/phong.vert does. The stages of the CPU
// pipeline are templates on the scalar type: float is the renderer, double its reference path
// (--precision double), one implementation for both.
#pragma once
#include <glm/glm.hpp>

#include "core/view.h"

namespace pcphong {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

// The varyings of a draw with material inputs (core/lighting.h, MaterialInputs): two sets of
// texture coordinates s, t, the colour r, g, b, a and the eye-space tangent x, y, z, w (phong.vert's
// v_texcoord0, v_texcoord1, v_color, v_tangent), at these indices. They are kept beside the set-up
// records, not in them, so that a draw without them carries nothing more. Under gouraud, which
// reads no tangent, the back face's diffuse and specular light sums take the tangent's place and
// the two after it (phong.vert's v_back_diffuse, v_back_specular; cpu/vertex_lighting.h).
constexpr int kInputVaryings = 14;
constexpr int kTexcoordVarying[2] = {0, 2};  // s of set 0 and of set 1; t follows
constexpr int kColourVarying = 4;
constexpr int kTangentVarying = 8;
constexpr int kBackDiffuseVarying = 8, kBackSpecularVarying = 11;
template <class T>
struct InputVaryingsT {
  T v[kInputVaryings];
};

// A vertex after the vertex shader: clip position plus the two varyings of phong.vert, and the
// material inputs' where the draw has them (the clipper interpolates them like the others).
template <class T>
struct ClipVertexT {
  Vec4<T> clip{T(0)};
  Vec3<T> normal{T(0)};    // eye space, not normalized (v_normal)
  Vec3<T> position{T(0)};  // eye space (v_position)
  bool made_by_clipper = false;  // the viewport transform differs for these (setup.cpp)
  InputVaryingsT<T> inputs{};
};
using ClipVertex = ClipVertexT<float>;

// Matrix times vector, columns accumulated left to right: (((c0 x + c1 y) + c2 z) + c3 w) in
// every component, each step rounded. Always inlined: returned through the stack, its 4-byte
// stores were read back as one 16-byte load, which the processor cannot forward (perf, 'tiny').
template <class T>
[[gnu::always_inline]] inline Vec4<T> multiply(const glm::mat<4, 4, T>& m, const Vec4<T>& v) {
  return ((m[0] * v.x + m[1] * v.y) + m[2] * v.z) + m[3] * v.w;
}
template <class T>
[[gnu::always_inline]] inline Vec3<T> multiply(const glm::mat<3, 3, T>& m, const Vec3<T>& v) {
  return (m[0] * v.x + m[1] * v.y) + m[2] * v.z;
}

// Runs the vertex shader on one vertex (mesh data is float; the arithmetic is T).
// Always inlined, as multiply is.
template <class T>
[[gnu::always_inline]] inline ClipVertexT<T> transform_vertex(const DrawMatricesT<T>& d, const glm::vec3& position, const glm::vec3& normal) {
  const Vec4<T> p(Vec3<T>(position), T(1));
  ClipVertexT<T> v;
  v.position = Vec3<T>(multiply(d.model_view, p));
  v.normal = multiply(d.normal_matrix, Vec3<T>(normal));
  v.clip = multiply(d.mvp, p);
  return v;
}


}  // namespace pcphong
