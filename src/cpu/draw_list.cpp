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
    item.mesh.positions = mesh.positions;
    item.mesh.normals = mesh.normals;
    item.mesh.indices = mesh.indices;
    item.mesh.topology = mesh.topology;
    item.world = inst.world;
    item.material = phong_material(scene, mesh.material);
    if (uses_material_inputs(scene, mesh)) {
      item.inputs = true;
      item.material_inputs = material_inputs(scene, mesh.material);
      item.material_inputs.unlit = !mesh.lit;
      for (int slot = 0; slot < kTextureSlots; ++slot)
        if (const TextureImage* image = item.material_inputs.textures[slot].image) item.textures[slot] = texture_view(*image);
      for (int set = 0; set < 2; ++set)
        if (mesh.texcoords[set].size() == mesh.positions.size()) item.mesh.texcoords[set] = mesh.texcoords[set];
      if (mesh.colors.size() == mesh.positions.size()) item.mesh.colors = mesh.colors;
    }
  }
  return list;
}

}  // namespace pcphong
