#include "core/renderer.h"

namespace pcphong {

const std::vector<RendererEntry>& renderer_registry() {
  static const std::vector<RendererEntry> entries = {
      {"cpu", "pcphong's scanline rasterizer with a selectable t_w model", make_cpu_renderer},
      {"mesa", "Mesa OpenGL 3.3 core offscreen (EGL surfaceless or OSMesa), GLSL Phong", make_mesa_renderer},
  };
  return entries;
}

std::unique_ptr<Renderer> make_renderer(const std::string& name) {
  for (const RendererEntry& e : renderer_registry())
    if (e.name == name) return e.make();
  throw RenderError("unknown renderer '" + name + "'");
}

}  // namespace pcphong
