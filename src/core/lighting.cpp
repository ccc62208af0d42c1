// Twin of shaders/phong.frag: change one, change the other (tests/test_lighting.cpp checks both).
#include "core/lighting.h"

#include <algorithm>
#include <cmath>

#include "core/shader_math.h"

namespace pcphong {

PhongMaterial phong_material(const Material& m) {
  PhongMaterial p;
  const glm::vec3 base = glm::clamp(m.base_color, 0.0f, 1.0f);
  const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
  const float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
  p.diffuse = base * (1.0f - metallic);
  p.specular = glm::mix(glm::vec3(0.04f), base, metallic);
  // The emission is constant over the material: added to the ambient term once, here, and the
  // shader receives the sum as its u_ambient.
  p.ambient = 0.05f * base + m.emissive;
  const double alpha = double(roughness) * roughness;
  const double s = alpha > 0.0 ? 2.0 / (alpha * alpha) - 2.0 : 128.0;
  p.shininess = float(std::clamp(s, 1.0, 128.0));
  p.double_sided = m.double_sided;
  return p;
}

PhongMaterial phong_material(const Scene& scene, int material_index) {
  if (material_index < 0 || material_index >= int(scene.materials.size())) return phong_material(Material{});
  return phong_material(scene.materials[material_index]);
}

bool uses_material_inputs(const Scene& scene, const Mesh& mesh) {
  if (!mesh.colors.empty() || !mesh.lit) return true;
  if (mesh.material < 0 || mesh.material >= int(scene.materials.size())) return false;
  const Material& m = scene.materials[std::size_t(mesh.material)];
  return m.base_color_texture.texture >= 0 || m.metallic_roughness_texture.texture >= 0 ||
         m.occlusion_texture.texture >= 0 || m.emissive_texture.texture >= 0 ||
         (m.normal_texture.texture >= 0 && !mesh.tangents.empty()) || m.alpha_mode != Material::AlphaMode::Opaque;
}

bool scene_blends(const Scene& scene) {
  for (const Instance& i : scene.instances) {
    const int m = scene.meshes[std::size_t(i.mesh)].material;
    if (m >= 0 && m < int(scene.materials.size()) && scene.materials[std::size_t(m)].alpha_mode == Material::AlphaMode::Blend)
      return true;
  }
  return false;
}

namespace {
// A texture reference's image and sampler, or none where the image is missing or not decoded.
InputTexture input_texture(const Scene& scene, const TextureRef& ref) {
  InputTexture out;
  out.texcoord = std::clamp(ref.texcoord, 0, 1);
  if (ref.texture < 0 || ref.texture >= int(scene.textures.size())) return out;
  const Texture& texture = scene.textures[std::size_t(ref.texture)];
  if (texture.image < 0 || texture.image >= int(scene.images.size()) || scene.images[std::size_t(texture.image)].levels.empty())
    return out;
  out.image = &scene.images[std::size_t(texture.image)];
  out.sampler = texture.sampler;
  return out;
}
}  // namespace

MaterialInputs material_inputs(const Scene& scene, int material_index) {
  const Material m = material_index >= 0 && material_index < int(scene.materials.size())
                         ? scene.materials[std::size_t(material_index)]
                         : Material{};
  const PhongMaterial phong = phong_material(m);
  MaterialInputs in;
  in.factor = glm::vec4(glm::clamp(m.base_color, 0.0f, 1.0f), std::clamp(m.base_alpha, 0.0f, 1.0f));
  in.metallic = std::clamp(m.metallic, 0.0f, 1.0f);
  in.one_minus_metallic = 1.0f - in.metallic;
  in.dielectric_specular = glm::vec3(0.04f) * in.one_minus_metallic;
  in.shininess = phong.shininess;
  in.roughness = std::clamp(m.roughness, 0.0f, 1.0f);
  in.occlusion_strength = m.occlusion_strength;
  in.emissive = m.emissive;
  in.double_sided = m.double_sided;
  in.textures[kBaseColour] = input_texture(scene, m.base_color_texture);
  in.textures[kMetallicRoughness] = input_texture(scene, m.metallic_roughness_texture);
  in.textures[kOcclusion] = input_texture(scene, m.occlusion_texture);
  in.textures[kEmissive] = input_texture(scene, m.emissive_texture);
  in.textures[kNormal] = input_texture(scene, m.normal_texture);
  in.normal_scale = m.normal_scale;
  if (m.alpha_mode == Material::AlphaMode::Mask) in.alpha_cutoff = m.alpha_cutoff;
  in.blend = m.alpha_mode == Material::AlphaMode::Blend;
  return in;
}

MaterialInputs mesh_material_inputs(const Scene& scene, const Mesh& mesh) {
  MaterialInputs in = material_inputs(scene, mesh.material);
  in.unlit = !mesh.lit;
  if (mesh.tangents.size() != mesh.positions.size()) in.textures[kNormal] = {};
  return in;
}

float shininess_of_roughness(float r) {
  const float alpha = r * r;
  return std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 128.0f);
}

PhongMaterial phong_at(const MaterialInputs& m, const glm::vec3& base, const MaterialTexels& texels) {
  PhongMaterial p;
  float metallic = m.metallic, one_minus_metallic = m.one_minus_metallic;
  glm::vec3 dielectric = m.dielectric_specular;
  p.shininess = m.shininess;
  if (m.textures[kMetallicRoughness].image) {
    const glm::vec4& mr = texels.at[kMetallicRoughness];
    metallic = m.metallic * mr.b;
    one_minus_metallic = 1.0f - metallic;
    dielectric = glm::vec3(0.04f) * one_minus_metallic;
    p.shininess = shininess_of_roughness(m.roughness * mr.g);
  }
  p.ambient = 0.05f * base;
  // glTF's 1 + strength (occlusion - 1), in the form llvmpipe computes it: NIR's algebraic pass
  // turns a + c (b - a) into flrp(a, b, c), lowered as a (1 - c) + b c (measured: every pixel of
  // textured-corridor's ambient equal only in this form).
  if (m.textures[kOcclusion].image)
    p.ambient = p.ambient * ((1.0f - m.occlusion_strength) + texels.at[kOcclusion].r * m.occlusion_strength);
  p.ambient = p.ambient + m.emissive * glm::vec3(texels.at[kEmissive]);
  p.diffuse = base * one_minus_metallic;
  p.specular = dielectric + base * metallic;
  p.double_sided = m.double_sided;
  return p;
}

PhongMaterial largest_coefficients(const MaterialInputs& m, const PhongMaterial& material) {
  if (!m.textures[kMetallicRoughness].image) return material;
  PhongMaterial p = material;
  const glm::vec3 base(m.factor);
  p.diffuse = base;  // metallic 0
  p.specular = glm::max(glm::vec3(0.04f), base);  // 0.04 (1 - m) + base m lies between them
  p.shininess = 128.0f;
  return p;
}

EyeLight default_light() {
  EyeLight l;
  l.type = 0;
  l.to_light = glm::normalize(glm::vec3(-0.4f, 0.6f, 0.7f));
  l.color = glm::vec3(1.0f);
  return l;
}

std::vector<EyeLight> eye_lights(const Scene& scene, const glm::dmat4& view) {
  std::vector<EyeLight> out;
  if (scene.lights.empty()) {
    out.push_back(default_light());
    return out;
  }
  for (const Light& light : scene.lights) {
    if (out.size() == std::size_t(kMaxLights)) break;
    EyeLight e;
    e.type = light.type == Light::Type::Directional ? 0 : light.type == Light::Type::Point ? 1 : 2;
    e.position = glm::vec3(view * glm::dvec4(light.position, 1.0));
    const glm::dvec3 dir = glm::normalize(glm::dvec3(view * glm::dvec4(light.direction, 0.0)));
    e.to_light = glm::vec3(-dir);
    e.spot_direction = glm::vec3(dir);
    e.color = light.color * light.intensity;
    e.range = light.range;
    e.cos_outer = float(std::cos(double(light.outer_cone)));
    e.cos_inner = float(std::cos(double(light.inner_cone)));
    out.push_back(e);
  }
  return out;
}

namespace {

// Light `light`'s direction l (unit, towards it) and attenuation at eye position p: phong.frag's
// statements for them.
template <class T>
void light_at(const EyeLight& light, const glm::vec<3, T>& p, glm::vec<3, T>& l, T& att) {
  using V = glm::vec<3, T>;
  l = V(light.to_light);
  att = T(1);
  if (light.type == 0) return;
  const V d = V(light.position) - p;
  const T dist2 = shader_dot(d, d);
  l = d * (T(1) / std::sqrt(dist2));
  att = T(1) / std::max(dist2, T(1e-8f));
  if (light.range > 0.0f) {
    const T r = dist2 / (T(light.range) * T(light.range));  // (d / range)^2
    const T window = std::clamp(T(1) - r * r, T(0), T(1));
    att *= window * window;
  }
  if (light.type == 2) {
    const T cd = shader_dot(V(light.spot_direction), -l);
    const T f = std::clamp((cd - T(light.cos_outer)) / std::max(T(light.cos_inner) - T(light.cos_outer), T(1e-4f)),
                           T(0), T(1));
    att *= f * f;
  }
}

}  // namespace

// Each line is one GLSL statement of phong.frag, in the shader's order of operations as llvmpipe
// executes it (core/shader_math.h): no fused multiply-adds, dot() from the last component.
template <class T>
glm::vec<3, T> phong_as(const PhongMaterial& m, const std::vector<EyeLight>& lights, glm::vec<3, T> n,
                        glm::vec<3, T> p, bool orthographic, T* ndl_out, T* rdv_out) {
  using V = glm::vec<3, T>;
  const V v = orthographic ? V(0, 0, 1) : shader_normalize(-p);
  V c = V(m.ambient);
  int index = 0;
  for (const EyeLight& light : lights) {
    const int i = index++;
    V l;
    T att;
    light_at(light, p, l, att);
    const T ndl = shader_dot(n, l);
    if (ndl_out) ndl_out[i] = ndl;
    if (ndl > T(0)) {
      const V r = (T(2) * ndl) * n - l;  // reflect(-l, n)
      const T rdv = std::max(shader_dot(r, v), T(0));
      if (rdv_out) rdv_out[i] = rdv;
      c += (att * V(light.color)) * (V(m.diffuse) * ndl + V(m.specular) * shader_pow(rdv, T(m.shininess)));
    }
  }
  return c;
}

template <class T>
LightSums<T> light_sums_as(const std::vector<EyeLight>& lights, glm::vec<3, T> n, glm::vec<3, T> p, bool orthographic,
                           float shininess) {
  using V = glm::vec<3, T>;
  const V v = orthographic ? V(0, 0, 1) : shader_normalize(-p);
  LightSums<T> out{V(0), V(0)};
  for (const EyeLight& light : lights) {
    V l;
    T att;
    light_at(light, p, l, att);
    const T ndl = shader_dot(n, l);
    if (ndl > T(0)) {
      const V r = (T(2) * ndl) * n - l;
      const V lit = att * V(light.color);
      out.diffuse += lit * ndl;
      out.specular += lit * shader_pow(std::max(shader_dot(r, v), T(0)), T(shininess));
    }
  }
  return out;
}

// phong.frag's normal texture block, statement for statement (no fused operations, dot() from the
// last component, cross() written out as the shader writes it).
template <class T>
glm::vec<3, T> normal_mapped(const glm::vec<3, T>& n, const glm::vec<4, T>& tangent, const glm::vec4& texel, float scale) {
  using V = glm::vec<3, T>;
  const V t = shader_normalize(V(tangent));
  const V b = V(n.y * t.z - n.z * t.y, n.z * t.x - n.x * t.z, n.x * t.y - n.y * t.x) * tangent.w;
  V m = V(glm::vec3(texel)) * T(2) - T(1);
  m.x = m.x * T(scale);
  m.y = m.y * T(scale);
  m = shader_normalize(m);
  return shader_normalize((t * m.x + b * m.y) + n * m.z);
}

template glm::vec<3, float> normal_mapped(const glm::vec<3, float>&, const glm::vec<4, float>&, const glm::vec4&, float);
template glm::vec<3, double> normal_mapped(const glm::vec<3, double>&, const glm::vec<4, double>&, const glm::vec4&, float);

float colour_per_normal_radian(const PhongMaterial& m, const std::vector<EyeLight>& lights, const glm::vec3& n,
                               const glm::vec3& p, bool orthographic, float turn) {
  const glm::vec3 v = orthographic ? glm::vec3(0, 0, 1) : glm::normalize(-p);
  glm::vec3 sum(0.0f);
  for (const EyeLight& light : lights) {
    glm::vec3 l;
    float att;
    light_at(light, p, l, att);
    const glm::vec3 r = 2.0f * glm::dot(n, l) * n - l;
    const float rdv = std::min(1.0f, std::max(glm::dot(r, v), 0.0f) + 4.0f * turn);
    const float specular_rate = 4.0f * m.shininess * std::pow(rdv, std::max(m.shininess - 1.0f, 0.0f));
    sum += att * light.color * (m.diffuse + specular_rate * m.specular);
  }
  return std::max({sum.r, sum.g, sum.b});
}

template LightSums<float> light_sums_as(const std::vector<EyeLight>&, glm::vec<3, float>, glm::vec<3, float>, bool, float);
template LightSums<double> light_sums_as(const std::vector<EyeLight>&, glm::vec<3, double>, glm::vec<3, double>, bool,
                                         float);

template glm::vec<3, float> phong_as(const PhongMaterial&, const std::vector<EyeLight>&, glm::vec<3, float>,
                                     glm::vec<3, float>, bool, float*, float*);
template glm::vec<3, double> phong_as(const PhongMaterial&, const std::vector<EyeLight>&, glm::vec<3, double>,
                                      glm::vec<3, double>, bool, double*, double*);

}  // namespace pcphong
