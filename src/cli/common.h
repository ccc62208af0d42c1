// What the subcommands share: exit codes, scene arguments, and the options every render takes.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/renderer.h"
#include "core/scene.h"
#include "core/view.h"

namespace pcphong::cli {

// The documented exit codes (README, "Exit codes"; `pcphong --help`).
enum ExitCode : int {
  kExitPass = 0,
  kExitWarning = 1,
  kExitFailure = 2,
  kExitSizeMismatch = 3,
  kExitFileError = 4,   // unreadable or malformed scene, unwritable output, no GL context
  kExitUsage = 5,       // unknown flag, bad value
};

// A bad command line; what() names the flag. Exit code 5.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A scene argument: a built-in name, "builtin" (all of them), a .gltf/.glb file, or a directory
// searched recursively for .gltf/.glb files. Throws UsageError for a name that is none of these.
struct SceneSource {
  std::string name;  // for reports and folder names
  std::string path;  // empty for a built-in scene
};
std::vector<SceneSource> resolve_scenes(const std::vector<std::string>& args);
// Throws SceneError (exit 4).
Scene load_scene(const SceneSource& source);

ViewportSize parse_size(const std::string& text);  // "WxH"; throws UsageError naming --size
// "X,Y,W,H" inside the framebuffer, or empty for the whole of it; throws UsageError naming --viewport.
ViewportRect parse_viewport(const std::string& text, ViewportSize framebuffer);

// --camera: "scene" (the scene's first camera, or the default one if it has none), "default"
// (frame the bounding box), or an index.
int parse_camera(const std::string& text, const Scene& scene);

// Options shared by render, reference, compare and trade.
struct CommonOptions {
  std::string size = "640x480";
  std::string viewport;  // empty: the whole framebuffer
  std::string camera = "scene";
  RenderOptions render;
  std::string interp = "smooth";
  bool approximate_edges = false;
  std::string precision = "float";
  std::string renderer = "cpu";  // the renderer held against Mesa (--renderer)
};
void add_cpu_options(CLI::App& cmd, CommonOptions& o);
void add_mesa_options(CLI::App& cmd, CommonOptions& o);
void add_view_options(CLI::App& cmd, CommonOptions& o);
// --renderer NAME|PATH.so (the renderer held against Mesa: the built-in "cpu", or a plug-in) and
// --renderer-option KEY=VALUE (repeatable; a plug-in's own settings).
void add_renderer_options(CLI::App& cmd, std::string& renderer, std::vector<std::string>& options);
inline void add_renderer_options(CLI::App& cmd, CommonOptions& o) {
  add_renderer_options(cmd, o.renderer, o.render.renderer_options);
}
// Whether --renderer names pcphong's own CPU renderer, whose --model, --precision and edges apply.
inline bool is_builtin_cpu(const std::string& renderer) { return renderer == "cpu"; }
// The label of a render by `renderer`: its model for the built-in one, else the renderer's name.
std::string render_label(const Renderer& renderer, const RenderOptions& options);

// Checks the model name early (exit 5, naming --model).
void check_model(const std::string& name);

// "a,b,,c" -> {"a", "b", "c"}: the comma-separated lists of --models, --threads and the like.
std::vector<std::string> split_list(const std::string& text);

// The command line this process was started with, for the reports' provenance.
void set_command_line(int argc, char** argv);
const std::string& command_line();

// Prints each scene warning once, prefixed "pcphong: warning: ".
void print_warnings(const Scene& scene);

}  // namespace pcphong::cli
