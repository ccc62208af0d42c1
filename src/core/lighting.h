// The lighting formula of pcphong, once in C++. Its twin in GLSL is shaders/phong.frag; the two
// are kept equal operation by operation, and tests/test_lighting.cpp pins them together.
#pragma once
#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene.h"

namespace pcphong {

// Phong coefficients derived from glTF metallic-roughness factors by one documented mapping:
//   diffuse  k_d = base * (1 - metallic)
//   specular k_s = mix(0.04, base, metallic)          (glTF's dielectric F0 of 0.04)
//   ambient  k_a = 0.05 * base
//   exponent s   = clamp(2 / alpha^2 - 2, 1, 128), alpha = roughness^2
// The exponent is the Blinn-Phong equivalent of a Beckmann lobe of width alpha (Walter et al.
// 2007, eq. 30). It is capped at 128: llvmpipe's pow is exp2(y*log2(x)) with about 1.2e-5
// relative error at y = 128 (MESA.md), i.e. under 0.004 LSB of an 8-bit channel, and its input
// error is amplified s times, so higher exponents start to cost conformance, not realism.
struct PhongMaterial {
  glm::vec3 ambient{0.0f};
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  float shininess = 1.0f;
  bool double_sided = false;
};

PhongMaterial phong_material(const Material& m);

// The largest of a colour's three channels: what the bounds take of a coefficient (an LSB is a
// channel's).
inline float max_channel(const glm::vec3& v) { return std::max({v.r, v.g, v.b}); }
PhongMaterial phong_material(const Scene& scene, int material_index);

// The textures a material reads, each sampled per pixel (glTF 2.0 spec. 3.9): base colour and
// emissive are sRGB (GL_SRGB8_ALPHA8), metallic-roughness, occlusion and normal linear (GL_RGBA8).
enum TextureSlot { kBaseColour, kMetallicRoughness, kOcclusion, kEmissive, kNormal, kTextureSlots };
constexpr bool slot_is_srgb(int slot) { return slot == kBaseColour || slot == kEmissive; }

struct InputTexture {
  const TextureImage* image = nullptr;  // none: not read (its texel is 1)
  Sampler sampler;
  int texcoord = 0;                     // the mesh's texcoords it reads, 0 or 1
};

// A material whose coefficients vary per pixel: its base colour baseColorFactor * baseColorTexture
// * COLOR_0 (glTF 2.0 spec. 3.9.2), its metallic and roughness from their texture, its ambient
// term from the occlusion texture and its emission from the emissive one, the same mapping applied
// per pixel (phong_at). What the fragment shader's MATERIAL_INPUTS receives as uniforms
// (shaders/phong.frag).
struct MaterialInputs {
  glm::vec4 factor{1.0f};              // clamped to [0, 1]
  float metallic = 1.0f;               // clamped to [0, 1]
  float one_minus_metallic = 0.0f;     // 1 - metallic, rounded once
  glm::vec3 dielectric_specular{0.0f}; // 0.04 (1 - metallic), rounded once
  float shininess = 1.0f;
  float roughness = 1.0f;              // clamped to [0, 1]; read with a metallic-roughness texture
  float occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};            // emissiveFactor * emissive strength
  bool double_sided = false;
  InputTexture textures[kTextureSlots];
  // A pixel whose base colour alpha is below this is discarded (alphaMode MASK); -1: none is.
  float alpha_cutoff = -1.0f;
  // alphaMode BLEND: the lit colour is blended over the frame with the base colour's alpha, as
  // GL blends with SRC_ALPHA, ONE_MINUS_SRC_ALPHA (and ONE, ONE_MINUS_SRC_ALPHA for alpha).
  bool blend = false;
  // The mesh's points or lines have no normals (Mesh::lit false): the colour is the base colour,
  // unlit. Set per draw, from the mesh (material_inputs leaves it false).
  bool unlit = false;
  float normal_scale = 1.0f;  // the normal texture's scale (textures[kNormal], read with tangents only)
};

// Whether a mesh is drawn with per-pixel material inputs: its material has a texture or alphaMode
// MASK or BLEND, or the mesh has vertex colours or is unlit. Draws without them keep the per-material coefficients.
bool uses_material_inputs(const Scene& scene, const Mesh& mesh);
MaterialInputs material_inputs(const Scene& scene, int material_index);
// A mesh's draw of its material's inputs: unlit where the mesh is, and without the normal texture
// where the mesh has no tangents (it is then drawn by its interpolated normals).
MaterialInputs mesh_material_inputs(const Scene& scene, const Mesh& mesh);
// Whether a draw of the scene blends (alphaMode BLEND): its colours then depend on the frame's
// stored values, which an 8-bit frame rounds (shade.h, blend_over).
bool scene_blends(const Scene& scene);

// A pixel's texels, one per slot (1 where the material has no such texture).
struct MaterialTexels {
  glm::vec4 at[kTextureSlots] = {glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f), glm::vec4(1.0f)};
};

// The coefficients at a pixel whose base colour is `base` (factor * texel * colour), in float,
// operation for operation as phong.frag computes them:
//   metallic m = metallic factor * texel.b, roughness r = roughness factor * texel.g
//     (or the material's, rounded once, without a metallic-roughness texture)
//   k_a = 0.05 base * ((1 - occlusion strength) + occlusion.r * occlusion strength)
//         + emissive * emissive texel
//   k_d = base (1 - m), k_s = 0.04 (1 - m) + base m, s = clamp(2 / (r^2)^2 - 2, 1, 128)
// Without an occlusion texture the ambient is not scaled.
PhongMaterial phong_at(const MaterialInputs& m, const glm::vec3& base, const MaterialTexels& texels = {});

// The largest coefficients phong_at can give a material over every texel, colour and pixel, for
// the lighting's error bound (cpu/sensitivity.h grows with each of them): base at most its factor,
// metallic anywhere in [0, factor], the exponent up to 128 with a metallic-roughness texture.
PhongMaterial largest_coefficients(const MaterialInputs& m, const PhongMaterial& material);

// A normal texture's normal (glTF 2.0 spec. 3.9.3), statement for statement as phong.frag computes
// it from the unit interpolated normal n, the interpolated tangent (xyz, w the bitangent's sign)
// and the texel (linear RGB):
//   t = normalize(tangent.xyz), b = cross(n, t) tangent.w, m = normalize((2 texel - 1) (s, s, 1)),
//   n' = normalize((t m.x + b m.y) + n m.z)
template <class T>
glm::vec<3, T> normal_mapped(const glm::vec<3, T>& n, const glm::vec<4, T>& tangent, const glm::vec4& texel, float scale);

// The exponent of roughness r, in float as phong.frag computes it per pixel.
float shininess_of_roughness(float r);

constexpr int kMaxLights = 8;

// A light in eye space, with its intensity folded into its colour, exactly as the shader's
// uniforms receive it.
struct EyeLight {
  int type = 0;                  // 0 directional, 1 point, 2 spot (shader: u_light_type)
  glm::vec3 position{0.0f};      // eye space (point, spot)
  glm::vec3 to_light{0, 0, 1};   // eye space, unit, towards the light (directional)
  glm::vec3 spot_direction{0, 0, -1};  // eye space, unit, direction the spot shines
  glm::vec3 color{1.0f};         // colour * intensity
  float range = 0.0f;            // 0 = infinite
  float cos_outer = 0.0f, cos_inner = 1.0f;
};

// The scene's lights (or the default light when it has none) in eye space for this view matrix.
// At most kMaxLights are used; the CLI warns about the rest.
std::vector<EyeLight> eye_lights(const Scene& scene, const glm::dmat4& view);

// The default light: a white directional light from above-left behind the viewer, fixed in eye
// space so that every default view is lit the same way.
EyeLight default_light();

// Phong reflection (Phong 1975) summed over the lights:
//   c = k_a + sum_i att_i * c_i * (k_d * max(N.L_i, 0) + [N.L_i > 0] k_s * max(R_i.V, 0)^s)
// with R_i = reflect(-L_i, N), V = normalize(-P) (or +Z for orthographic), N unit length.
// att_i: 1/d^2 with the KHR_lights_punctual range window for point and spot lights, times the
// spot cone falloff; 1 for directional lights.
// Evaluated in T: float as the shader does, double for the CPU's reference path (material and
// lights stay the float values the shader receives). Where ndl and rdv are given, light i's N.L_i
// goes to ndl[i] and, where N.L_i > 0, max(R_i.V, 0) to rdv[i] (adaptive shading's bound,
// cpu/chord_bound.h).
template <class T>
glm::vec<3, T> phong_as(const PhongMaterial& m, const std::vector<EyeLight>& lights, glm::vec<3, T> normal_unit,
                        glm::vec<3, T> position_eye, bool orthographic, T* ndl = nullptr, T* rdv = nullptr);
// The diffuse and specular light sums apart, L_d = sum_i att_i c_i max(N.L_i, 0) and
// L_s = sum_i att_i c_i [N.L_i > 0] max(R_i.V, 0)^s: the colour phong_as lights is k_a + k_d L_d +
// k_s L_s up to rounding. rate:N's shading points of a textured draw, whose pixels take their own
// coefficients (cpu/shade_inputs.cpp).
template <class T>
struct LightSums {
  glm::vec<3, T> diffuse, specular;
};
template <class T>
LightSums<T> light_sums_as(const std::vector<EyeLight>& lights, glm::vec<3, T> normal_unit, glm::vec<3, T> position_eye,
                           bool orthographic, float shininess);

// How fast the lit colour can change, per radian, while the unit normal n turns by up to `turn`
// radians, at eye position p: the largest channel of
//   sum_i att_i c_i (k_d + 4 s k_s min(1, R_i.V + 4 turn)^(s - 1))
// (cpu/sensitivity.h's normal term: N.L moves by at most the angle, R.V by 4 times it, and
// (R.V)^s by s (R.V)^(s-1) times that, R.V at most R_i.V + 4 turn over the turn). Times 255: LSB.
// Not covered, as there: the specular term's jump where N.L crosses 0.
float colour_per_normal_radian(const PhongMaterial& m, const std::vector<EyeLight>& lights, const glm::vec3& n,
                               const glm::vec3& p, bool orthographic, float turn);

inline glm::vec3 phong(const PhongMaterial& m, const std::vector<EyeLight>& lights, glm::vec3 normal_unit,
                       glm::vec3 position_eye, bool orthographic) {
  return phong_as<float>(m, lights, normal_unit, position_eye, orthographic);
}

}  // namespace pcphong
