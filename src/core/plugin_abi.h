// The two crossings of the plug-in ABI (include/pcphong/renderer_plugin.h), as plain functions:
// a Scene resolved for one view into the C structs a plug-in receives, and the frame a plug-in
// drew, checked, into an Image. No C++ type crosses; mesh arrays are lent, not copied.
#pragma once
#include <string>
#include <vector>

#include "core/image.h"
#include "core/scene.h"
#include "core/view.h"
#include "pcphong/renderer_plugin.h"

namespace pcphong {

// Owns the arrays that `scene` points into; mesh positions, normals and indices stay the Scene's
// (glm::vec3 is three packed floats), so the Scene must outlive it.
struct PluginScene {
  std::vector<pcphong_mesh> meshes;
  std::vector<pcphong_instance> instances;
  std::vector<pcphong_material> materials;  // one per scene material, then the default material
  std::vector<pcphong_light> lights;
  std::vector<pcphong_mesh_inputs> mesh_inputs;          // version 2
  std::vector<pcphong_material_inputs> material_inputs;  // parallel to materials
  std::vector<pcphong_texture> textures;
  std::vector<std::vector<pcphong_mip_level>> levels;    // per texture; the texels stay the Scene's
  pcphong_scene scene{};
  PluginScene() = default;
  PluginScene(const PluginScene&) = delete;  // `scene` points into the vectors above
  PluginScene& operator=(const PluginScene&) = delete;
};

// Fills `out` (reusing its storage) with the scene as the reference's shaders receive it for this
// view: draw_matrices, phong_material, eye_lights.
void make_plugin_scene(const Scene& scene, const View& view, PluginScene& out);

// The View a plug-in scene describes (framebuffer, viewport, matrices, projection kind).
View view_of(const pcphong_view& view);

// Reads a plug-in's frame into `image`, checking it against the view: its size, its colour format,
// that colour is finite, depth finite in [0, 1], coverage 0 or 1. With `colour8`, float colour is
// converted as GL converts for an RGBA8 target. Throws RenderError whose message begins with
// `label` and names the first bad pixel; `image` is then left as it was.
void read_plugin_frame(const pcphong_frame& frame, const pcphong_view& view, bool colour8, const std::string& label,
                       Image& image);

}  // namespace pcphong
