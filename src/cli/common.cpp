#include "cli/common.h"

#include "cli/isolated_renderer.h"
#include "cli/renderer_registry.h"
#include "core/plugin_renderer.h"

#include <sstream>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cpu/models/tw_model.h"
#include "scene/builtin_scenes.h"
#include "io/texture_files.h"
#include "scene/gltf_io.h"

namespace pcphong::cli {

namespace fs = std::filesystem;

namespace {
bool is_gltf(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".gltf" || e == ".glb";
}
}  // namespace

std::vector<SceneSource> resolve_scenes(const std::vector<std::string>& args) {
  std::vector<SceneSource> out;
  for (const std::string& a : args) {
    if (a == "builtin") {
      for (const BuiltinScene& b : builtin_scenes())
        if (b.in_builtin_set) out.push_back({b.name, ""});
    } else if (find_builtin_scene(a)) {
      out.push_back({a, ""});
    } else if (fs::is_directory(a)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(a))
        if (e.is_regular_file() && is_gltf(e.path())) found.push_back(e.path());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw UsageError(a + ": the directory holds no .gltf or .glb file");
      for (const fs::path& p : found) out.push_back({p.stem().string(), p.string()});
    } else if (fs::exists(a) || is_gltf(a)) {
      out.push_back({fs::path(a).stem().string(), a});
    } else {
      throw UsageError("'" + a + "' is neither a built-in scene (pcphong scenes list), a file nor a directory");
    }
  }
  return out;
}

Scene load_scene(const SceneSource& s) {
  if (s.path.empty()) return find_builtin_scene(s.name)->make();
  Scene scene = load_gltf(s.path);
  decode_scene_images(scene, s.path);
  return scene;
}

ViewportSize parse_size(const std::string& text) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t used = 0;
    const int w = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("width");
    const std::string hs = text.substr(x + 1);
    const int h = std::stoi(hs, &used);
    if (used != hs.size()) throw std::invalid_argument("height");
    if (w < 1 || h < 1 || w > 16384 || h > 16384) throw std::out_of_range("range");
    return {w, h};
  } catch (const std::exception&) {
    throw UsageError("--size: '" + text + "' is not WIDTHxHEIGHT with each between 1 and 16384");
  }
}

ViewportRect parse_viewport(const std::string& text, ViewportSize fb) {
  if (text.empty()) return {};
  int v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4 || v[2] < 1 || v[3] < 1 ||
      v[0] < 0 || v[1] < 0 || v[0] + v[2] > fb.width || v[1] + v[3] > fb.height)
    throw UsageError("--viewport: '" + text + "' is not X,Y,W,H inside the " + std::to_string(fb.width) + "x" +
                     std::to_string(fb.height) + " framebuffer");
  return {v[0], v[1], v[2], v[3]};
}

namespace {

// N[,N...] as indices, or nothing when `spec` is not such a list.
std::optional<std::vector<int>> camera_indices(const std::string& spec) {
  std::vector<int> out;
  for (const std::string& item : split_list(spec)) {
    if (item.empty() || item.size() > 6 || item.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    out.push_back(std::stoi(item));
  }
  if (out.empty()) return std::nullopt;
  return out;
}

bool is_camera_keyword(const std::string& spec) {
  return spec == "default" || spec == "first" || spec == "scene" || spec == "all";
}

}  // namespace

void add_camera_options(CLI::App& cmd, CameraChoice& c, bool one_view) {
  const std::string values = one_view ? "default | first (the scene's first camera, else default) | N"
                                      : "all (default and every scene camera) | scene (every scene camera, else "
                                        "default) | first | default (frame the bounds) | N[,N...]";
  cmd.add_option("--camera", c.spec, values)
      ->capture_default_str()
      ->group("View")
      ->check([one_view](const std::string& v) -> std::string {
        if (!is_camera_keyword(v) && !camera_indices(v)) return "'" + v + "' is not " + (one_view ? "default, first or N" : "all, scene, first, default or N[,N...]");
        if (one_view && (v == "all" || v == "scene" || camera_indices(v).value_or(std::vector<int>{0}).size() > 1))
          return "'" + v + "' names several views; this command draws one (default, first or N)";
        return "";
      });
  cmd.add_option("--camera-aspect", c.aspect,
                 "viewport (a glTF camera's yfov kept, the viewport's aspect: no stretching, glTF 3.10.1) | "
                 "scene (its aspectRatio as given, stretched to the viewport)")
      ->capture_default_str()->check(CLI::IsMember({"viewport", "scene"}))->group("View");
  // The old name, refused with a pointer to the new one rather than taken as a second option.
  static std::string old_name_value;
  cmd.add_option("--cameras", old_name_value)
      ->check(CLI::Validator([](std::string&) { return std::string("--cameras is now --camera (the same values)"); }, "", ""))
      ->group("");
}

std::vector<int> resolve_cameras(const CameraChoice& c, const Scene& scene, const std::string& scene_name, bool one_view) {
  const int count = int(scene.cameras.size());
  std::vector<int> cams;
  if (c.spec == "default") {
    cams = {kDefaultCamera};
  } else if (c.spec == "first") {
    cams = {count > 0 ? 0 : kDefaultCamera};
  } else if (c.spec == "scene" || c.spec == "all") {
    if (c.spec == "all" || count == 0) cams.push_back(kDefaultCamera);
    for (int i = 0; i < count; ++i) cams.push_back(i);
  } else if (const auto indices = camera_indices(c.spec)) {
    for (int n : *indices) {
      if (n >= count)
        throw UsageError("--camera: " + std::to_string(n) + " is not a camera of " + scene_name + ", which has " +
                         (count == 0 ? std::string("none (use default)") : std::to_string(count) + " (0 to " + std::to_string(count - 1) + ")"));
      cams.push_back(n);
    }
  } else {
    throw UsageError("--camera: '" + c.spec + "' is not all, scene, first, default or N[,N...]");
  }
  if (one_view && cams.size() != 1)
    throw UsageError("--camera: '" + c.spec + "' names " + std::to_string(cams.size()) + " views of " + scene_name +
                     "; this command draws one (default, first or N)");
  return cams;
}

std::string camera_label(int camera) { return camera == kDefaultCamera ? "default" : "cam" + std::to_string(camera); }

void add_view_options(CLI::App& cmd, CommonOptions& o, bool one_view) {
  cmd.add_option("--size", o.size, "Viewport WIDTHxHEIGHT, each 1..16384")->capture_default_str()->group("View");
  cmd.add_option("--viewport", o.viewport, "glViewport X,Y,W,H inside the framebuffer (default: all of it)")->group("View");
  add_camera_options(cmd, o.camera, one_view);
}

void add_cpu_options(CLI::App& cmd, CommonOptions& o) {
  std::string names;
  for (const std::string& n : model_names()) names += (names.empty() ? "" : " | ") + n;
  names += " | plane-noperspective";
  cmd.add_option("--model", o.render.model, "t_w model: " + names)->capture_default_str()->group("CPU renderer");
  cmd.add_flag("--approximate-edges", o.approximate_edges,
               "Span ends on the edges from the model too (default: the exact formula)")
      ->group("CPU renderer")
      ->each([&o](const std::string&) { o.render.exact_edges = false; });
  cmd.add_option("--precision", o.precision, "float (as Mesa) | double (the reference path of exact or plane)")
      ->capture_default_str()->check(CLI::IsMember({"float", "double"}))->group("CPU renderer")
      ->each([&o](const std::string& v) { o.render.precision = v == "double" ? Precision::Double : Precision::Float; });
  cmd.add_option("--threads", o.render.threads, "Render threads, 0 = one per core")
      ->capture_default_str()->check(whole_number(0, 256))->group("CPU renderer");
}

void add_renderer_options(CLI::App& cmd, std::string& renderer, std::vector<std::string>& options,
                          IsolationFlags& isolation) {
  cmd.add_option("--renderer", renderer,
                 "The renderer held against Mesa: cpu (built in) | PATH.so (a plug-in built against "
                 "include/pcphong/renderer_plugin.h)")
      ->capture_default_str()->group("Renderer");
  cmd.add_option("--renderer-option", options, "KEY=VALUE passed to the renderer (repeatable)")
      ->check([](const std::string& v) { return v.find('=') == std::string::npos ? "'" + v + "' is not KEY=VALUE" : ""; })
      ->group("Renderer");
  CLI::Option* isolate = cmd.add_flag("--isolate", isolation.isolate,
                                      "Draw the built-in renderers (cpu, mesa) in worker processes too, as plug-ins are drawn")
                             ->group("Renderer");
  cmd.add_flag("--no-isolate", isolation.no_isolate, "Draw every renderer in pcphong's own process (to debug a plug-in under gdb)")
      ->excludes(isolate)->group("Renderer");
  cmd.add_option("--timeout", isolation.timeout_seconds,
                 "Seconds a render in a worker may take before the worker is killed (status timeout)")
      ->capture_default_str()->check(number(0.001, 1e6))->group("Renderer");
  cmd.add_option("--memory-limit", isolation.memory_limit_bytes,
                 "A worker's address space, e.g. 2G or 512M (status resource when a render exceeds it); none by default")
      ->transform(CLI::AsSizeValue(false))->group("Renderer");
}

std::unique_ptr<Renderer> open_renderer(const std::string& name, const IsolationFlags& flags, bool timing) {
  const bool isolate = !flags.no_isolate && (flags.isolate || (names_plugin_file(name) && !timing));
  if (!isolate) return make_renderer(name);
  return make_isolated_renderer(name, {true, flags.timeout_seconds, flags.memory_limit_bytes, {}});
}

std::string render_label(const Renderer& renderer, const RenderOptions& options) {
  return renderer.name() == "cpu" ? options.model : renderer.name();
}

void add_mesa_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--backend", o.render.backend, "egl | osmesa")
      ->capture_default_str()->check(CLI::IsMember({"egl", "osmesa"}))->group("Mesa reference");
  cmd.add_option("--driver", o.render.driver, "llvmpipe | softpipe")
      ->capture_default_str()->check(CLI::IsMember({"llvmpipe", "softpipe"}))->group("Mesa reference");
}

namespace {
std::string format_bound(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

CLI::Validator whole_number(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long n = v.empty() ? 0 : std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE || n < lo || n > hi)
          return "'" + v + "' is not a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "");
}

CLI::Validator number(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = v.empty() ? 0.0 : std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(x >= lo && x <= hi))  // NaN fails both
          return "'" + v + "' is not a number from " + format_bound(lo) + " to " + format_bound(hi);
        return "";
      },
      "NUMBER in [" + format_bound(lo) + ", " + format_bound(hi) + "]", "");
}

void set_footer(CLI::App& cmd, const std::string& notes, std::initializer_list<const char*> examples) {
  std::string text = notes.empty() ? "" : notes + "\n\n";
  text += "Examples:";
  for (const char* e : examples) text += std::string("\n  ") + e;
  cmd.footer(text);
}

void check_model(const std::string& name) {
  try {
    make_model(name);
  } catch (const UnknownModel& e) {
    throw UsageError(std::string("--model: ") + e.what());
  }
}

void print_warnings(const Scene& scene) {
  for (const std::string& w : scene.warnings) std::cerr << "pcphong: warning: " << w << "\n";
}

namespace {
std::string& stored_command_line() {
  static std::string line;
  return line;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string& line = stored_command_line();
  line = "pcphong";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
}

const std::string& command_line() { return stored_command_line(); }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace pcphong::cli
