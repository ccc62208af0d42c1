// Stage 1 for the `gouraud` model: the lighting at the vertices, as shaders/gouraud.vert computes
// it. The two varyings a vertex carries through clipping and set-up, eye normal and eye position
// (transform.h), are replaced by the lit colours of the front and of the back face; set-up makes
// their plane equations as it does the normal's and the position's, and the shade stage writes
// the face's colour without lighting (shade.h, ShadeContext::lit_vertices). A draw with material
// inputs carries light sums instead, weighed per pixel (light_vertex_sums, shade_inputs.cpp).
#pragma once
#include <vector>

#include "core/lighting.h"
#include "cpu/transform.h"

namespace pcphong {

struct DrawList;  // draw_list.h
template <class T>
struct InstanceVertices;  // draw.h

// normal <- phong(normalize(normal), position), the front face's colour; position <- the back
// face's, phong(-normalize(normal), position), for a double-sided material (glTF 2.0 spec. 3.9.2),
// else the front's. core/lighting.h's arithmetic, which phong_lighting.glsl's equals.
void light_vertex(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                  Vec3<float>& normal, Vec3<float>& position);

// For a draw with material inputs, whose coefficients vary per pixel, the light sums instead of
// the lit colours (core/lighting.h, LightSums; shaders/phong.vert, LIT_VERTICES): normal <- the
// front face's diffuse sum, phong(normalize(normal), position) with coefficients (0, 1, 0),
// position <- its specular sum, with (0, 0, 1), at the material's exponent; and where `back` is
// given, the back face's two (the front's for a single-sided material) into its
// kBackDiffuseVarying and kBackSpecularVarying. The pixel's colour is then k_a + k_d L_d + k_s L_s
// from its own coefficients.
void light_vertex_sums(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                       Vec3<float>& normal, Vec3<float>& position, InputVaryingsT<float>* back);

// A block of an instance's vertices lit together by the wide target (light_vertices): their eye
// normals and positions a channel an array, and the lighting's results, out[face * materials + q]
// for face 0 (front) and 1 (back, double-sided only) and each material q lit with (the material's
// own, or for light sums (0, 1, 0) then (0, 0, 1) at its exponent: light_vertex_sums').
struct VertexLightBlock {
  static constexpr int kVertices = 256;  // a multiple of kLitTogether vectors of any target
  alignas(64) float normal[3][kVertices];
  alignas(64) float position[3][kVertices];
  alignas(64) float out[4][3][kVertices];
  int count = 0;
};

// light_vertex (light_vertex_sums for a draw with material inputs: the front face's in place, the
// back face's into v.back_sums) on every vertex of the instance (after transform_vertices), and
// marks it lit, so that set-up lights the vertices it transforms again for clipping as well.
void light_vertices(const DrawList& list, InstanceVertices<float>& v);

// Vertex i's material-input varyings (draw_list.h, input_varyings), and where the instance is lit
// the back face's light sums in them (light_vertices').
template <class T>
InputVaryingsT<T> vertex_inputs(const DrawList& list, const InstanceVertices<T>& v, std::uint32_t i);

}  // namespace pcphong
