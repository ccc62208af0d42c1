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
    DrawItem& item = list.items.emplace_back();
    item.mesh = {mesh.positions, mesh.normals, mesh.indices, {}, {}};
    item.world = inst.world;
    item.material = phong_material(scene, mesh.material);
    if (uses_material_inputs(scene, mesh)) {
      item.inputs = true;
      item.material_inputs = material_inputs(scene, mesh.material);
      if (item.material_inputs.image) item.texture = texture_view(*item.material_inputs.image);
      const auto& uv = mesh.texcoords[std::size_t(item.material_inputs.texcoord)];
      if (uv.size() == mesh.positions.size()) item.mesh.texcoords = uv;
      if (mesh.colors.size() == mesh.positions.size()) item.mesh.colors = mesh.colors;
    }
  }
  return list;
}

}  // namespace pcphong
