// pcphong's CPU renderer as a renderer plug-in (include/pcphong/renderer_plugin.h). The registry's
// "cpu" goes through this descriptor, exactly as a plug-in loaded from a file does, and the affine
// example plug-in (examples/affine_plugin.cpp) wraps it.
#pragma once
#include <string>
#include <vector>

#include "core/renderer.h"
#include "pcphong/renderer_plugin.h"

namespace pcphong {

const pcphong_renderer_plugin* cpu_renderer_plugin();

// The descriptor's options for these settings: model=, edges=exact|model, precision=float|double,
// then RenderOptions::renderer_options.
std::vector<std::string> cpu_plugin_options(const RenderOptions& options);

}  // namespace pcphong
