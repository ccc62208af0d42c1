#include "cli/common.h"

#include <sstream>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cpu/models/tw_model.h"
#include "scene/builtin_scenes.h"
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
      for (const BuiltinScene& b : builtin_scenes()) out.push_back({b.name, ""});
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
  return load_gltf(s.path);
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

int parse_camera(const std::string& text, const Scene& scene) {
  if (text == "scene") return scene.cameras.empty() ? kDefaultCamera : 0;
  if (text == "default") return kDefaultCamera;
  try {
    std::size_t used = 0;
    const int n = std::stoi(text, &used);
    if (used == text.size() && n >= 0 && n < int(scene.cameras.size())) return n;
  } catch (const std::exception&) {
  }
  throw UsageError("--camera: '" + text + "' is not 'scene', 'default' or a camera index below " +
                   std::to_string(scene.cameras.size()));
}

void add_view_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--size", o.size, "Viewport WIDTHxHEIGHT, each 1..16384")->capture_default_str()->group("View");
  cmd.add_option("--viewport", o.viewport, "glViewport X,Y,W,H inside the framebuffer (default: all of it)")->group("View");
  cmd.add_option("--camera", o.camera, "scene (its first camera, else default) | default (frame the bounds) | N")
      ->capture_default_str()->group("View");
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
      ->capture_default_str()->check(CLI::Range(0, 256))->group("CPU renderer");
}

void add_renderer_options(CLI::App& cmd, std::string& renderer, std::vector<std::string>& options) {
  cmd.add_option("--renderer", renderer,
                 "The renderer held against Mesa: cpu (built in) | PATH.so (a plug-in built against "
                 "include/pcphong/renderer_plugin.h)")
      ->capture_default_str()->group("Renderer");
  cmd.add_option("--renderer-option", options, "KEY=VALUE passed to the renderer (repeatable)")
      ->check([](const std::string& v) { return v.find('=') == std::string::npos ? "'" + v + "' is not KEY=VALUE" : ""; })
      ->group("Renderer");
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
