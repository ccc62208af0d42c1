// A Renderer over a plug-in descriptor (include/pcphong/renderer_plugin.h): a shared library loaded
// with dlopen (`--renderer PATH.so`), or a descriptor linked in, as pcphong's own CPU renderer is
// registered (cli/renderer_registry.cpp). Every error is a RenderError (exit 4) of one line that
// begins with the plug-in's label.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/renderer.h"
#include "pcphong/renderer_plugin.h"

namespace pcphong {

// A render's settings as the plug-in's "key=value" options. Plug-ins loaded from a file receive
// RenderOptions::renderer_options; the built-in CPU registration adds its model, edges and precision.
using PluginSettings = std::function<std::vector<std::string>(const RenderOptions&)>;

// Checks the descriptor (ABI version first, then its functions) and creates an instance. `library`
// keeps a loaded library open for as long as the renderer lives.
std::unique_ptr<Renderer> make_plugin_renderer(const pcphong_renderer_plugin* plugin, const std::string& label,
                                               PluginSettings settings, std::shared_ptr<void> library = {});

// dlopen's `path` and finds PCPHONG_PLUGIN_ENTRY_SYMBOL in it.
std::unique_ptr<Renderer> load_plugin_renderer(const std::string& path);

// Whether a --renderer value names a file rather than a registered renderer: it has a '/' or ends
// in ".so".
bool names_plugin_file(const std::string& renderer);

}  // namespace pcphong
