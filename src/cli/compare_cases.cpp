#include "cli/compare_cases.h"

#include <chrono>
#include <filesystem>
#include <map>

#include "core/lighting.h"
#include "cpu/models/tw_model.h"
#include "io/image_io.h"
#include "report/inspector_data.h"

namespace pcphong::cli {

namespace fs = std::filesystem;

std::string default_against(const std::string& model) {
  const auto m = make_model(model);
  return m->screen_linear() ? "noperspective" : m->lights_vertices() ? "gouraud" : "smooth";
}

void write_case_images(const std::string& dir, const Image& cpu, const Image& mesa, const CaseReport& c) {
  fs::create_directories(dir);
  write_image((fs::path(dir) / "cpu.png").string(), cpu);
  write_image((fs::path(dir) / "mesa.png").string(), mesa);
  const DiffImages d = diff_images(mesa, cpu, c.result);
  const std::map<std::string, std::string> meta = {{"scale", std::to_string(d.scale)}};
  write_rgba8((fs::path(dir) / ("diff_x" + std::to_string(d.scale) + ".png")).string(), c.result.width, c.result.height,
              d.difference, meta);
  write_rgba8((fs::path(dir) / "heat.png").string(), c.result.width, c.result.height, d.heat);
  write_rgba8((fs::path(dir) / "coverage.png").string(), c.result.width, c.result.height, d.coverage);
  write_text_file((fs::path(dir) / "result.json").string(), case_json(c).dump(1) + "\n");
}

CaseSettings settings_for_scene(CaseSettings s, const Scene& scene, bool builtin_cpu) {
  const std::string& model = s.o.render.model;
  if (!builtin_cpu || (model != "exact" && model != "affine") || s.o.render.precision == Precision::Double) return s;
  for (const Instance& i : scene.instances)
    if (uses_material_inputs(scene, scene.meshes[std::size_t(i.mesh)])) {
      s.bounds = true;
      break;
    }
  return s;
}

CaseReport compare_case(const Scene& scene, const std::string& scene_name, int camera, bool several,
                        const CaseSettings& s, Renderer& cpu, Renderer& mesa, CaseFrames* frames) {
  CaseFrames own;
  if (!frames) frames = &own;
  const auto started = std::chrono::steady_clock::now();
  const ViewportSize size = parse_size(s.o.size);
  const View view = make_view(scene, camera, size, parse_viewport(s.o.viewport, size), s.o.camera.aspect_policy());
  RenderOptions options = s.o.render;
  options.record_primitives = true;  // both sides say which triangle won each pixel
  parse_interp(s.against, options.interp);  // one of interp_name's (--against)
  // The inspector shows every pixel's bound, so it is recorded whenever there is an inspector.
  options.record_bounds = s.bounds || s.inspector;
  mesa.render_into(scene, view, options, frames->reference);
  const Image& reference = frames->reference;
  // The comparison reads 8-bit colour, which the CPU's fast path writes; a blending scene is drawn
  // in float as Mesa's is, since blending over an 8-bit frame reads its rounded values.
  options.colour8 = !scene_blends(scene);
  cpu.render_into(scene, view, options, frames->candidate);
  const Image& candidate = frames->candidate;
  if (s.bounds && candidate.error_bound_lsb.empty())
    throw RenderError(cpu.name() + ": records no per-pixel error bounds, which --bounds judges by");
  CaseReport c;
  c.scene = scene_name;
  c.camera = camera_label(camera);
  c.name = several ? scene_name + "@" + c.camera : scene_name;
  c.model = render_label(cpu, s.o.render);
  c.against = s.against;
  c.backend = options.backend;
  c.driver = options.driver;
  c.gl_renderer = reference.metadata.at("gl_renderer");
  c.mesa_version = reference.metadata.at("mesa_version");
  c.bounds = s.bounds;
  c.thresholds = s.t;
  c.result = compare_images(reference, candidate, s.t, s.bounds ? &candidate.error_bound_lsb : nullptr);
  c.case_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!s.out.empty()) {
    const std::string dir = (fs::path(s.out) / c.name).string();
    write_case_images(dir, candidate, reference, c);
    // Keyed by the case's folder below the cases root: <model>/<case name>, unique across models.
    const std::string key = fs::path(s.out).filename().string() + "/" + c.name;
    if (s.inspector) write_inspector_data((fs::path(dir) / "pixels.js").string(), key, reference, candidate);
  }
  return c;
}

}  // namespace pcphong::cli
