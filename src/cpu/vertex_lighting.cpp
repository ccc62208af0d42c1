#include "cpu/vertex_lighting.h"

#include "core/shader_math.h"
#include "cpu/draw.h"
#include "cpu/draw_list.h"
#include "cpu/shade_wide.h"

#include <algorithm>
#include <type_traits>

namespace pcphong {

void light_vertex(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                  Vec3<float>& normal, Vec3<float>& position) {
  const Vec3<float> n = shader_normalize(normal);
  const Vec3<float> front = phong(material, lights, n, position, orthographic);
  const Vec3<float> back = material.double_sided ? phong(material, lights, -n, position, orthographic) : front;
  normal = front;
  position = back;
}

namespace {

// The coefficients of one light sum at the material's exponent: (0, 1, 0) for L_d, (0, 0, 1) for
// L_s (shaders/phong.vert, diffuse_sum and specular_sum).
PhongMaterial sum_coefficients(const PhongMaterial& material, bool specular) {
  PhongMaterial m;
  (specular ? m.specular : m.diffuse) = glm::vec3(1.0f);
  m.shininess = material.shininess;
  return m;
}

// light_vertices by the wide target (WideVertexLighting), VertexLightBlock::kVertices at a time.
void light_vertices_wide(WideVertexLighting light, const DrawList& list, const DrawItem& item, InstanceVertices<float>& v) {
  const bool sums = item.inputs;
  const PhongMaterial diffuse_only = sum_coefficients(item.material, false), specular_only = sum_coefficients(item.material, true);
  const PhongMaterial* const materials[2] = {sums ? &diffuse_only : &item.material, &specular_only};
  const int material_count = sums ? 2 : 1, faces = item.material.double_sided ? 2 : 1;
  thread_local VertexLightBlock block;
  for (std::size_t begin = 0; begin < v.window.size(); begin += VertexLightBlock::kVertices) {
    block.count = int(std::min<std::size_t>(VertexLightBlock::kVertices, v.window.size() - begin));
    for (int j = 0; j < block.count; ++j)
      for (int c = 0; c < 3; ++c)
        block.normal[c][j] = v.window[begin + std::size_t(j)].normal[c], block.position[c][j] = v.window[begin + std::size_t(j)].position[c];
    light(list.lights, list.orthographic, materials, material_count, item.material.double_sided, block);
    // The back face's results are the front's for a single-sided material (light_vertex's).
    const int back = faces == 2 ? material_count : 0;
    for (int j = 0; j < block.count; ++j) {
      WindowVertex& w = v.window[begin + std::size_t(j)];
      float* back_sums = sums ? &v.back_sums[6 * (begin + std::size_t(j))] : nullptr;
      for (int c = 0; c < 3; ++c) {
        w.normal[c] = block.out[0][c][j];
        w.position[c] = block.out[sums ? 1 : back][c][j];
        if (sums) back_sums[c] = block.out[back][c][j], back_sums[3 + c] = block.out[back + 1][c][j];
      }
    }
  }
}

}  // namespace

void light_vertex_sums(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                       Vec3<float>& normal, Vec3<float>& position, InputVaryingsT<float>* back) {
  const PhongMaterial diffuse_only = sum_coefficients(material, false), specular_only = sum_coefficients(material, true);
  const Vec3<float> n = shader_normalize(normal), p = position;
  normal = phong(diffuse_only, lights, n, p, orthographic);
  position = phong(specular_only, lights, n, p, orthographic);
  if (!back) return;
  const Vec3<float> back_diffuse = material.double_sided ? phong(diffuse_only, lights, -n, p, orthographic) : normal;
  const Vec3<float> back_specular = material.double_sided ? phong(specular_only, lights, -n, p, orthographic) : position;
  for (int k = 0; k < 3; ++k) back->v[kBackDiffuseVarying + k] = back_diffuse[k], back->v[kBackSpecularVarying + k] = back_specular[k];
}

void light_vertices(const DrawList& list, InstanceVertices<float>& v) {
  const DrawItem& item = list.items[std::size_t(v.instance)];
  v.back_sums.resize(item.inputs ? 6 * v.window.size() : 0);
  v.lit = true;
  if (const WideVertexLighting wide = wide_vertex_lighting()) return light_vertices_wide(wide, list, item, v);
  for (std::size_t i = 0; i < v.window.size(); ++i) {
    WindowVertex& w = v.window[i];
    if (!item.inputs) {
      light_vertex(item.material, list.lights, list.orthographic, w.normal, w.position);
      continue;
    }
    InputVaryingsT<float> back;
    light_vertex_sums(item.material, list.lights, list.orthographic, w.normal, w.position, &back);
    std::copy_n(&back.v[kBackDiffuseVarying], 6, &v.back_sums[6 * i]);
  }
}

template <class T>
InputVaryingsT<T> vertex_inputs(const DrawList& list, const InstanceVertices<T>& v, std::uint32_t i) {
  const DrawItem& item = list.items[std::size_t(v.instance)];
  InputVaryingsT<T> in = input_varyings<T>(item.mesh, i);
  if constexpr (std::is_same_v<T, float>)
    if (v.lit) std::copy_n(&v.back_sums[6 * std::size_t(i)], 6, &in.v[kBackDiffuseVarying]);
  return in;
}

template InputVaryingsT<float> vertex_inputs(const DrawList&, const InstanceVertices<float>&, std::uint32_t);
template InputVaryingsT<double> vertex_inputs(const DrawList&, const InstanceVertices<double>&, std::uint32_t);

}  // namespace pcphong
