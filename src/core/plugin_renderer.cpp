#include "core/plugin_renderer.h"

#include <dlfcn.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "core/lighting.h"
#include "core/plugin_abi.h"

namespace pcphong {
namespace {

constexpr std::size_t kErrorSize = 512;

class PluginRenderer final : public Renderer {
 public:
  PluginRenderer(const pcphong_renderer_plugin& plugin, std::string label, PluginSettings settings,
                 std::shared_ptr<void> library)
      : library_(std::move(library)), plugin_(plugin), label_(std::move(label)), settings_(std::move(settings)) {
    char error[kErrorSize] = "";
    if (plugin_.create(&instance_, error, sizeof error) != 0) throw RenderError(label_ + ": create failed: " + message(error));
  }
  ~PluginRenderer() override { plugin_.destroy(instance_); }
  PluginRenderer(const PluginRenderer&) = delete;
  PluginRenderer& operator=(const PluginRenderer&) = delete;

  std::string name() const override { return plugin_.name; }

  void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) override {
    if (options.span_stats)
      throw RenderError(label_ + ": span statistics are the C++ CPU renderer's own (make_cpu_renderer), not the plug-in ABI's");
    if (plugin_.abi_version < 2)
      for (const Mesh& mesh : scene.meshes)
        if (uses_material_inputs(scene, mesh) || mesh.topology != Topology::Triangles)
          throw RenderError(label_ + ": an ABI version-1 plug-in cannot draw the textures, vertex colours, points and lines of '" +
                            scene.name + "' (mesh '" + mesh.name + "'; they need version 2)");
    make_plugin_scene(scene, view, scene_);
    const std::vector<std::string> settings = settings_(options);
    std::vector<const char*> keys;
    for (const std::string& s : settings) keys.push_back(s.c_str());
    keys.push_back(nullptr);
    const pcphong_request request{options.colour8 ? PCPHONG_COLOUR_UNORM8 : PCPHONG_COLOUR_FLOAT,
                                  std::uint32_t(std::max(0, options.threads)), options.record_primitives ? 1 : 0,
                                  options.record_bounds ? 1 : 0, keys.data()};
    pcphong_frame drawn{};
    char error[kErrorSize] = "";
    // The plug-in's call is the frame time, as the clear and draw are Mesa's: reading and checking
    // the frame afterwards is the readback.
    const auto start = std::chrono::steady_clock::now();
    const int status = plugin_.render(instance_, &scene_.scene, &request, &drawn, error, sizeof error);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (status != 0) throw RenderError(label_ + ": render failed: " + message(error));
    read_plugin_frame(drawn, scene_.scene.view, options.colour8, label_, frame);
    if (!options.record_primitives) frame.primitive.clear();
    if (!options.record_bounds) frame.error_bound_lsb.clear(), frame.texture_bound_lsb.clear();
    frame.metadata["renderer"] = plugin_.name;
    if (library_) frame.metadata["plugin"] = label_;
    frame.metadata["frame_ms"] = std::to_string(ms);
  }

 private:
  // The plug-in's message, cut at the first line break: errors are one line.
  static std::string message(const char* error) {
    std::string m(error, strnlen(error, kErrorSize));
    if (const auto nl = m.find('\n'); nl != std::string::npos) m.resize(nl);
    return m.empty() ? "(no message)" : m;
  }

  std::shared_ptr<void> library_;  // declared first: closed after the instance is destroyed
  const pcphong_renderer_plugin& plugin_;
  std::string label_;
  PluginSettings settings_;
  void* instance_ = nullptr;
  PluginScene scene_;
};

}  // namespace

std::unique_ptr<Renderer> make_plugin_renderer(const pcphong_renderer_plugin* plugin, const std::string& label,
                                               PluginSettings settings, std::shared_ptr<void> library) {
  if (!plugin) throw RenderError(label + ": " PCPHONG_PLUGIN_ENTRY_SYMBOL "() returned no descriptor");
  if (plugin->abi_version != 1 && plugin->abi_version != PCPHONG_PLUGIN_ABI_VERSION)
    throw RenderError(label + ": plug-in ABI version " + std::to_string(plugin->abi_version) + ", this pcphong takes 1 or " +
                      std::to_string(PCPHONG_PLUGIN_ABI_VERSION));
  if (!plugin->name || !plugin->create || !plugin->render || !plugin->destroy)
    throw RenderError(label + ": the descriptor lacks its name, create, render or destroy");
  return std::make_unique<PluginRenderer>(*plugin, label, std::move(settings), std::move(library));
}

std::unique_ptr<Renderer> load_plugin_renderer(const std::string& path) {
  if (!std::filesystem::exists(path)) throw RenderError(path + ": no such plug-in file");
  // RTLD_LOCAL: a plug-in's symbols stay its own; RTLD_NOW: a missing symbol fails here, not mid-frame.
  void* handle = dlopen(std::filesystem::absolute(path).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw RenderError(path + ": cannot load: " + dlerror());
  std::shared_ptr<void> library(handle, [](void* h) { dlclose(h); });
  auto entry = reinterpret_cast<pcphong_renderer_plugin_entry_fn>(dlsym(handle, PCPHONG_PLUGIN_ENTRY_SYMBOL));
  if (!entry) throw RenderError(path + ": no " PCPHONG_PLUGIN_ENTRY_SYMBOL " symbol: not a pcphong renderer plug-in");
  return make_plugin_renderer(entry(), path, [](const RenderOptions& o) { return o.renderer_options; }, std::move(library));
}

bool names_plugin_file(const std::string& renderer) {
  return renderer.find('/') != std::string::npos ||
         (renderer.size() > 3 && renderer.compare(renderer.size() - 3, 3, ".so") == 0);
}

}  // namespace pcphong
