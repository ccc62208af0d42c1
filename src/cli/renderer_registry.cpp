#include "cli/renderer_registry.h"

#include "core/plugin_renderer.h"
#include "cpu/cpu_plugin.h"
#include "reference/mesa_renderer.h"

namespace pcphong {

std::unique_ptr<Renderer> make_cpu_plugin_renderer() {
  return make_plugin_renderer(cpu_renderer_plugin(), "cpu", cpu_plugin_options);
}

const std::vector<RendererEntry>& renderer_registry() {
  static const std::vector<RendererEntry> entries = {
      {"cpu", "pcphong's scanline rasterizer with a selectable t_w model (through the plug-in ABI)", make_cpu_plugin_renderer},
      {"mesa", "Mesa OpenGL 3.3 core offscreen (EGL surfaceless or OSMesa), GLSL Phong", make_mesa_renderer},
  };
  return entries;
}

std::unique_ptr<Renderer> make_renderer(const std::string& name) {
  if (names_plugin_file(name)) {
    std::unique_ptr<Renderer> r = load_plugin_renderer(name);
    // The reports and the trade tell renderers apart by name: a plug-in may not take a built-in's.
    for (const RendererEntry& e : renderer_registry())
      if (r->name() == e.name) throw RenderError(name + ": names itself '" + e.name + "', a built-in renderer's name");
    return r;
  }
  for (const RendererEntry& e : renderer_registry())
    if (e.name == name) return e.make();
  throw RenderError("unknown renderer '" + name + "' (a registered name, or a plug-in's path: ./NAME.so)");
}

}  // namespace pcphong
