// pcphong render SCENE -o FILE (the CPU rasterizer) and pcphong reference SCENE -o FILE (Mesa).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "cli/renderer_registry.h"
#include "io/image_io.h"

namespace pcphong::cli {

namespace {

struct RenderArgs {
  std::string scene, output;
  CommonOptions o;
};

int render_one(const RenderArgs& a, const std::string& renderer) {
  if (is_builtin_cpu(renderer)) check_model(a.o.render.model);
  if (a.o.render.precision == Precision::Double && a.o.render.model != "exact" && a.o.render.model != "plane")
    throw UsageError("--precision: double is the reference path of exact and plane; use it with one of them");
  const std::vector<SceneSource> sources = resolve_scenes({a.scene});
  if (sources.size() != 1) throw UsageError("SCENE: render takes one scene, '" + a.scene + "' names " + std::to_string(sources.size()));
  const Scene scene = load_scene(sources[0]);
  print_warnings(scene);
  const ViewportSize size = parse_size(a.o.size);
  const View view = make_view(scene, resolve_cameras(a.o.camera, scene, sources[0].name, true)[0], size,
                              parse_viewport(a.o.viewport, size), a.o.camera.aspect_policy());
  RenderOptions options = a.o.render;
  parse_interp(a.o.interp, options.interp);  // checked by --interp's IsMember
  // A PNG holds 8-bit colour: the renderers' 8-bit path writes exactly what it would be converted to.
  options.colour8 = std::filesystem::path(a.output).extension() == ".png";
  const std::unique_ptr<Renderer> r = open_renderer(renderer, a.o.isolation);
  Image image = r->render(scene, view, options);
  image.metadata["scene"] = sources[0].name;
  write_image(a.output, image);
  std::size_t shaded = 0;
  for (std::uint8_t c : image.covered) shaded += c;
  const std::string label = r->name() == "mesa" ? image.metadata["gl_renderer"] : render_label(*r, options);
  std::printf("%s: %s %s in %s ms, %zu pixels shaded -> %s\n", sources[0].name.c_str(), r->name().c_str(), label.c_str(),
              image.metadata["frame_ms"].c_str(), shaded, a.output.c_str());
  return kExitPass;
}

CLI::App* add_render_command(CLI::App& app, const char* name, const char* help, std::shared_ptr<RenderArgs> a) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("SCENE", a->scene, "Built-in name or .gltf/.glb file")->required();
  cmd->add_option("-o,--output", a->output, "Output image: .png (8-bit, as GL converts) or .exr (float)")->required();
  add_view_options(*cmd, a->o, true);
  return cmd;
}

}  // namespace

void register_render(CLI::App& app, Action& run) {
  auto cpu = std::make_shared<RenderArgs>();
  CLI::App* render = add_render_command(app, "render", "Render a scene with the CPU rasterizer", cpu);
  set_footer(*render, "", {"pcphong render grazing -o cpu.png --model cubic --size 800x600",
                           "pcphong render horizon -o ref.exr --precision double",
                           "pcphong render corridor -o mine.png --renderer ./my_renderer.so --renderer-option quality=high"});
  add_cpu_options(*render, cpu->o);
  add_renderer_options(*render, cpu->o);
  render->callback([&run, cpu] { run = [cpu] { return render_one(*cpu, cpu->o.renderer); }; });

  auto mesa = std::make_shared<RenderArgs>();
  CLI::App* reference = add_render_command(app, "reference", "Render a scene with Mesa OpenGL (the reference)", mesa);
  set_footer(*reference, "", {"pcphong reference grazing -o mesa.png",
                              "pcphong reference grazing -o mesa.exr --backend osmesa --driver softpipe --interp noperspective"});
  add_mesa_options(*reference, mesa->o);
  reference->add_option("--interp", mesa->o.interp, "Phong with normal and position interpolated smooth | noperspective, or gouraud (lit at the vertices)")
      ->capture_default_str()->check(CLI::IsMember(interp_names()))->group("Mesa reference");
  reference->callback([&run, mesa] { run = [mesa] { return render_one(*mesa, "mesa"); }; });
}

}  // namespace pcphong::cli
