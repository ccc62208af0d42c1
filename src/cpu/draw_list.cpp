#include "cpu/draw_list.h"

namespace pcphong {

DrawList draw_list(const Scene& scene, const View& view) {
  DrawList list;
  list.view = view;
  list.orthographic = view.resolved.projection == Camera::Projection::Orthographic;
  list.lights = eye_lights(scene, view.view);
  list.items.reserve(scene.instances.size());
  for (const Instance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes[std::size_t(inst.mesh)];
    list.items.push_back({{mesh.positions, mesh.normals, mesh.indices}, inst.world, phong_material(scene, mesh.material)});
  }
  return list;
}

}  // namespace pcphong
