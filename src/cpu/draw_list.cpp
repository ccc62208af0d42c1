#include "cpu/draw_list.h"

#include <algorithm>

#include "cpu/transform.h"

namespace pcphong {

bool all_white(std::span<const glm::vec4> colors) {
  return std::all_of(colors.begin(), colors.end(), [](const glm::vec4& c) { return c == glm::vec4(1.0f); });
}

std::vector<glm::vec4> eye_tangents(const glm::mat4& model_view, std::span<const glm::vec4> tangents) {
  const glm::mat3 m(model_view);
  std::vector<glm::vec4> out;
  out.reserve(tangents.size());
  for (const glm::vec4& t : tangents) out.push_back(glm::vec4(multiply(m, glm::vec3(t)), t.w));
  return out;
}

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
      item.material_inputs = mesh_material_inputs(scene, mesh);
      for (int slot = 0; slot < kTextureSlots; ++slot)
        if (const TextureImage* image = item.material_inputs.textures[slot].image) item.textures[slot] = texture_view(*image);
      for (int set = 0; set < 2; ++set)
        if (mesh.texcoords[set].size() == mesh.positions.size()) item.mesh.texcoords[set] = mesh.texcoords[set];
      if (mesh.colors.size() == mesh.positions.size()) item.mesh.colors = mesh.colors;
      item.white_vertices = all_white(item.mesh.colors);
      if (item.material_inputs.textures[kNormal].image) {
        item.eye_tangents = eye_tangents(draw_matrices(view, inst).model_view, mesh.tangents);
        item.mesh.tangents = item.eye_tangents;
      }
    }
  }
  return list;
}

}  // namespace pcphong
