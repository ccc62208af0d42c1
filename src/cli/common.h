// What the subcommands share: exit codes, scene arguments, and the options every render takes.
#pragma once
#include <cstdint>
#include <memory>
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
  kExitCrash = 6,       // a renderer's worker died (cli/isolated_renderer.h)
  kExitTimeout = 7,     // it did not answer within --timeout
  kExitResource = 8,    // it ran out of memory (--memory-limit)
  kExitUnexpectedPass = 9,  // conform: a case the expectations say fails passed (the baseline is stale)
  kExitInterrupted = 130,   // conform: Ctrl-C; what ran is written (128 + SIGINT, as a shell reports it)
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

// --camera, the one camera option of every subcommand that draws, its values the same in each:
//   default   the camera that frames the scene's bounding box;
//   first     the scene's first camera, else default;
//   scene     every scene camera, else default;
//   all       default and every scene camera;
//   N[,N...]  scene cameras by index.
// --camera-aspect viewport|scene: where a glTF camera's aspect comes from (core/view.h).
struct CameraChoice {
  std::string spec;
  std::string aspect = "viewport";
  CameraAspect aspect_policy() const { return aspect == "scene" ? CameraAspect::Scene : CameraAspect::Viewport; }
};
// Adds --camera (default `spec`) and --camera-aspect. With one_view, the subcommand draws one view
// and refuses a value that names several.
void add_camera_options(CLI::App& cmd, CameraChoice& c, bool one_view);
// The cameras `c` names in `scene`; throws UsageError naming --camera and the scene for an index
// the scene does not have, or, with one_view, for a value that names several views.
std::vector<int> resolve_cameras(const CameraChoice& c, const Scene& scene, const std::string& scene_name,
                                 bool one_view = false);
// The case-name suffix of a camera: "default" or "camN".
std::string camera_label(int camera);

// --isolate, --no-isolate, --timeout and --memory-limit: where a renderer draws (cli/isolated_renderer.h).
struct IsolationFlags {
  bool isolate = false;     // the built-in renderers in workers too
  bool no_isolate = false;  // every renderer in pcphong's process (a plug-in under gdb)
  double timeout_seconds = 60;
  std::uint64_t memory_limit_bytes = 0;
};

// Options shared by render, reference, compare and trade.
struct CommonOptions {
  std::string size = "640x480";
  std::string viewport;  // empty: the whole framebuffer
  CameraChoice camera{"first"};
  RenderOptions render;
  std::string interp = "smooth";
  bool approximate_edges = false;
  std::string precision = "float";
  std::string renderer = "cpu";  // the renderer held against Mesa (--renderer)
  IsolationFlags isolation;
};
void add_cpu_options(CLI::App& cmd, CommonOptions& o);
void add_mesa_options(CLI::App& cmd, CommonOptions& o);
// --size, --viewport, --camera and --camera-aspect (one_view: see add_camera_options).
void add_view_options(CLI::App& cmd, CommonOptions& o, bool one_view);
// --renderer NAME|PATH.so (the renderer held against Mesa: the built-in "cpu", or a plug-in) and
// --renderer-option KEY=VALUE (repeatable; a plug-in's own settings), and the IsolationFlags.
void add_renderer_options(CLI::App& cmd, std::string& renderer, std::vector<std::string>& options,
                          IsolationFlags& isolation);
inline void add_renderer_options(CLI::App& cmd, CommonOptions& o) {
  add_renderer_options(cmd, o.renderer, o.render.renderer_options, o.isolation);
}
// make_renderer(name), in a worker process where the flags ask for one: a plug-in by default, the
// built-in renderers (cpu, mesa) with --isolate, none with --no-isolate. `timing`: the commands
// that time frames (bench, trade) draw in-process unless --isolate: a worker's idle caller and
// its thread wake-ups moved a 1 ms frame by up to 2x (docs/runner.md).
std::unique_ptr<Renderer> open_renderer(const std::string& name, const IsolationFlags& flags, bool timing = false);
// Whether --renderer names pcphong's own CPU renderer, whose --model, --precision and edges apply.
inline bool is_builtin_cpu(const std::string& renderer) { return renderer == "cpu"; }
// The label of a render by `renderer`: its model for the built-in one, else the renderer's name.
std::string render_label(const Renderer& renderer, const RenderOptions& options);

// The check of every numeric option, one message for all: "--repeat: '0' is not a whole number from
// 1 to 1000" (CLI11 puts the option's name first; exit code 5). NaN and text are refused too.
CLI::Validator whole_number(long lo, long hi);
CLI::Validator number(double lo, double hi);

// A subcommand's help ends with `notes` (if any), then its examples, two or three command lines.
void set_footer(CLI::App& cmd, const std::string& notes, std::initializer_list<const char*> examples);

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
