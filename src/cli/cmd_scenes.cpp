// pcphong scenes list | scenes export DIR, and pcphong info SCENE.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "core/renderer.h"
#include "cpu/cpu_renderer.h"
#include "cpu/span_stats.h"
#include "io/texture_files.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_io.h"
#include "scene/scene_stats.h"

namespace pcphong::cli {

namespace {

int list_scenes() {
  for (const BuiltinScene& b : builtin_scenes()) std::printf("%-10s %s\n", b.name.c_str(), b.description.c_str());
  return kExitPass;
}

int export_scenes(const std::string& dir, const std::string& format) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw SceneError(dir + ": cannot create the directory (" + ec.message() + ")");
  for (const BuiltinScene& b : builtin_scenes()) {
    const std::string path = (std::filesystem::path(dir) / (b.name + "." + format)).string();
    if (format == "glb") save_glb(b.make(), path, png_of);
    else save_gltf(b.make(), path, png_of);
    std::printf("%s\n", path.c_str());
  }
  return kExitPass;
}

int print_info(const std::string& arg, const CommonOptions& o) {
  for (const SceneSource& src : resolve_scenes({arg})) {
    const Scene scene = load_scene(src);
    print_warnings(scene);
    const ViewportSize size = parse_size(o.size);
    const int camera = resolve_cameras(o.camera, scene, src.name, true)[0];
    const View view = make_view(scene, camera, size, parse_viewport(o.viewport, size), o.camera.aspect_policy());
    const SceneInfo s = scene_info(scene, view);
    std::printf("scene        %s%s%s\n", src.name.c_str(), src.path.empty() ? " (built-in)" : "  ", src.path.c_str());
    std::printf("triangles    %zu drawn (%zu vertices)\n", s.triangles_drawn, s.vertices);
    if (s.lines_drawn + s.points_drawn > 0) std::printf("lines        %zu drawn, points %zu\n", s.lines_drawn, s.points_drawn);
    std::printf("instances    %zu of %zu meshes\n", scene.instances.size(), scene.meshes.size());
    std::printf("materials    %zu\n", scene.materials.size());
    std::printf("lights       %zu%s\n", scene.lights.size(), scene.lights.empty() ? " (the default light is used)" : "");
    std::printf("cameras      %zu%s\n", scene.cameras.size(), scene.cameras.empty() ? " (the default camera frames the bounds)" : "");
    std::printf("bounds       (%g, %g, %g) to (%g, %g, %g)\n", s.bounds.min.x, s.bounds.min.y, s.bounds.min.z, s.bounds.max.x,
                s.bounds.max.y, s.bounds.max.z);
    const Camera& c = view.resolved;
    std::printf("view camera  %s: %s, znear %g, zfar %s\n", camera_label(camera).c_str(),
                c.projection == Camera::Projection::Perspective ? "perspective" : "orthographic", c.znear,
                c.zfar > 0 ? std::to_string(c.zfar).c_str() : "infinite");
    std::printf("eye depth    %g to %g (far/near %g), %zu vertices nearer than znear\n", s.eye_depth_min, s.eye_depth_max,
                s.eye_depth_min > 0 ? s.eye_depth_max / s.eye_depth_min : 0.0, s.vertices_behind_near);
    // The span ratio h = max(Z_B/Z_A, Z_A/Z_B) of every span the CPU renderer draws at this size.
    SpanStats stats;
    RenderOptions options;
    options.span_stats = &stats;
    make_cpu_renderer()->render(scene, view, options);  // span statistics: the C++ face
    const HDistribution d = h_distribution(stats);
    std::printf("span h       %zu spans, %zu pixels: median %.4g, p90 %.4g, p99 %.4g, max %.4g\n", d.spans, d.pixels,
                d.median, d.p90, d.p99, d.max);
    std::printf("h > 3        %.3f %% of spans, %.3f %% of span pixels (the paper: h rarely exceeds 3)\n",
                100 * d.spans_over_3, 100 * d.pixels_over_3);
  }
  return kExitPass;
}

}  // namespace

void register_scenes(CLI::App& app, Action& run) {
  CLI::App* scenes = app.add_subcommand("scenes", "The built-in, procedurally generated scenes");
  scenes->require_subcommand(1);
  set_footer(*scenes, "", {"pcphong scenes list", "pcphong scenes export /tmp/scenes --format glb"});
  scenes->add_subcommand("list", "List the built-in scenes")->callback([&run] { run = list_scenes; });
  CLI::App* ex = scenes->add_subcommand("export", "Write every built-in scene as glTF 2.0 into DIR");
  auto dir = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("gltf");
  ex->add_option("DIR", *dir, "Output directory")->required();
  ex->add_option("--format", *format, "gltf (+ .bin) | glb")->capture_default_str()->check(CLI::IsMember({"gltf", "glb"}));
  ex->callback([&run, dir, format] { run = [dir, format] { return export_scenes(*dir, *format); }; });

  CLI::App* info = app.add_subcommand("info", "Print what a scene holds and its depth range from a camera");
  set_footer(*info, "", {"pcphong info grazing", "pcphong info scene.glb --camera 3 --size 1920x1080"});
  auto scene = std::make_shared<std::string>();
  auto o = std::make_shared<CommonOptions>();
  info->add_option("SCENE", *scene, "Built-in name, 'builtin', .gltf/.glb file or directory")->required();
  add_view_options(*info, *o, true);
  info->callback([&run, scene, o] { run = [scene, o] { return print_info(*scene, *o); }; });
}

}  // namespace pcphong::cli
