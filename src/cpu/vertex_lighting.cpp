#include "cpu/vertex_lighting.h"

#include "core/shader_math.h"
#include "cpu/draw.h"

namespace pcphong {

void light_vertex(const PhongMaterial& material, const std::vector<EyeLight>& lights, bool orthographic,
                  Vec3<float>& normal, Vec3<float>& position) {
  const Vec3<float> n = shader_normalize(normal);
  const Vec3<float> front = phong(material, lights, n, position, orthographic);
  const Vec3<float> back = material.double_sided ? phong(material, lights, -n, position, orthographic) : front;
  normal = front;
  position = back;
}

void light_vertices(const DrawList& list, InstanceVertices<float>& v) {
  const PhongMaterial& material = list.items[std::size_t(v.instance)].material;
  for (WindowVertex& w : v.window) light_vertex(material, list.lights, list.orthographic, w.normal, w.position);
  v.lit = true;
}

}  // namespace pcphong
