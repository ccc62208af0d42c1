#include "cpu/vertex_lighting.h"

#include "core/shader_math.h"
#include "cpu/draw.h"
#include "cpu/draw_list.h"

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

void light_vertex_sums(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                       Vec3<float>& normal, Vec3<float>& position, InputVaryingsT<float>* back) {
  PhongMaterial diffuse_only, specular_only;
  diffuse_only.diffuse = glm::vec3(1.0f), specular_only.specular = glm::vec3(1.0f);
  diffuse_only.shininess = specular_only.shininess = material.shininess;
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
  v.lit = true;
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
