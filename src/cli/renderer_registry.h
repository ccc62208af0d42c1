// The renderers pcphong knows by name: the CPU rasterizer (through the plug-in ABI) and the Mesa
// reference. It names both, so it sits above core, cpu and reference, beside the CLI that uses it.
// A third renderer is one file implementing Renderer (core/renderer.h) and one line in
// renderer_registry.cpp; outside this tree, a plug-in given to --renderer PATH.so.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/renderer.h"

namespace pcphong {

struct RendererEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Renderer>()> make;
};

const std::vector<RendererEntry>& renderer_registry();
// A registered name, or a plug-in's path (names_plugin_file, core/plugin_renderer.h). Throws
// RenderError for an unknown name or a plug-in that cannot be loaded.
std::unique_ptr<Renderer> make_renderer(const std::string& name);

// The registry's "cpu": the CPU renderer through the plug-in ABI, as every plug-in is driven.
std::unique_ptr<Renderer> make_cpu_plugin_renderer();

}  // namespace pcphong
