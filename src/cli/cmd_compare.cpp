// pcphong compare SCENE|DIR ...: the CPU renderer against live Mesa, pixel by pixel.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "compare/compare.h"
#include "compare/report.h"
#include "cpu/models/tw_model.h"
#include "io/image_io.h"
#include "scene/gltf_io.h"

namespace pcphong::cli {

namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::vector<std::string> scenes;
  CommonOptions o;
  std::string against;  // empty: noperspective for screen-linear models, smooth otherwise
  std::string cameras = "all";
  std::string out, json, junit;
  bool bounds = false;
  CompareThresholds t;
};

// The cameras a case list covers: "all" = the default framing camera plus every scene camera.
std::vector<int> cameras_to_compare(const std::string& spec, const Scene& scene) {
  if (spec != "all") return {parse_camera(spec, scene)};
  std::vector<int> cams = {kDefaultCamera};
  for (int i = 0; i < int(scene.cameras.size()); ++i) cams.push_back(i);
  return cams;
}

void write_case_images(const std::string& dir, const Image& cpu, const Image& mesa, const CaseReport& c,
                       const CompareThresholds& t) {
  fs::create_directories(dir);
  write_image((fs::path(dir) / "cpu.png").string(), cpu);
  write_image((fs::path(dir) / "mesa.png").string(), mesa);
  const DiffImages d = diff_images(mesa, cpu, c.result);
  const std::map<std::string, std::string> meta = {{"scale", std::to_string(d.scale)}};
  write_rgba8((fs::path(dir) / ("diff_x" + std::to_string(d.scale) + ".png")).string(), c.result.width, c.result.height,
              d.difference, meta);
  write_rgba8((fs::path(dir) / "heat.png").string(), c.result.width, c.result.height, d.heat);
  write_rgba8((fs::path(dir) / "coverage.png").string(), c.result.width, c.result.height, d.coverage);
  write_text_file((fs::path(dir) / "result.json").string(), case_json(c, t).dump(1) + "\n");
}

CaseReport compare_case(const Scene& scene, const std::string& scene_name, int camera, bool several,
                        const CompareArgs& a, Renderer& cpu, Renderer& mesa, const std::string& against) {
  const ViewportSize size = parse_size(a.o.size);
  const View view = make_view(scene, camera, size, parse_viewport(a.o.viewport, size));
  RenderOptions options = a.o.render;
  options.record_primitives = true;  // both sides say which triangle won each pixel
  options.interp = against == "noperspective" ? Interp::NoPerspective : Interp::Smooth;
  options.record_bounds = a.bounds;
  const Image reference = mesa.render(scene, view, options);
  const Image candidate = cpu.render(scene, view, options);
  CaseReport c;
  c.scene = scene_name;
  c.camera = camera == kDefaultCamera ? "default" : "cam" + std::to_string(camera);
  c.name = several ? scene_name + "@" + c.camera : scene_name;
  c.model = a.o.render.model;
  c.against = against;
  c.backend = options.backend;
  c.driver = options.driver;
  c.gl_renderer = reference.metadata.at("gl_renderer");
  c.mesa_version = reference.metadata.at("mesa_version");
  c.bounds = a.bounds;
  c.result = compare_images(reference, candidate, a.t, a.bounds ? &candidate.error_bound_lsb : nullptr);
  c.cpu_ms = std::stod(candidate.metadata.at("frame_ms"));
  c.mesa_ms = std::stod(reference.metadata.at("frame_ms"));
  if (!a.out.empty()) write_case_images((fs::path(a.out) / c.name).string(), candidate, reference, c, a.t);
  return c;
}

int run_compare(const CompareArgs& a) {
  check_model(a.o.render.model);
  parse_viewport(a.o.viewport, parse_size(a.o.size));
  const std::string against =
      !a.against.empty() ? a.against : make_model(a.o.render.model)->screen_linear() ? "noperspective" : "smooth";
  const std::vector<SceneSource> sources = resolve_scenes(a.scenes);
  const std::unique_ptr<Renderer> cpu = make_renderer("cpu"), mesa = make_renderer("mesa");
  std::vector<CaseReport> cases;
  int exit_code = kExitPass;
  for (const SceneSource& src : sources) {
    Scene scene;
    try {
      scene = load_scene(src);
    } catch (const SceneError& e) {
      std::cerr << "pcphong: " << e.what() << "\n";
      exit_code = kExitFileError;
      continue;
    }
    print_warnings(scene);
    const std::vector<int> cams = cameras_to_compare(a.cameras, scene);
    for (int cam : cams) {
      cases.push_back(compare_case(scene, src.name, cam, cams.size() > 1, a, *cpu, *mesa, against));
      std::printf("%s\n", case_line(cases.back(), a.t).c_str());
      std::fflush(stdout);
    }
  }
  Verdict worst = Verdict::Pass;
  for (const CaseReport& c : cases) worst = std::max(worst, c.result.verdict);
  if (!a.out.empty()) write_text_file((fs::path(a.out) / "results.json").string(), summary_json(cases, a.t).dump(1) + "\n");
  if (!a.json.empty()) write_text_file(a.json, summary_json(cases, a.t).dump(1) + "\n");
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(cases, a.t));
  std::printf("%s\n", worst == Verdict::Pass ? "PASS" : worst == Verdict::Warning ? "WARNING" : "FAILURE");
  if (exit_code != kExitPass) return exit_code;
  return worst == Verdict::Pass ? kExitPass : worst == Verdict::Warning ? kExitWarning : kExitFailure;
}

}  // namespace

void register_compare(CLI::App& app, Action& run) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Render with the CPU and with Mesa, compare pixel by pixel, give a verdict");
  cmd->footer(
      "FAILURE if coverage mismatches > coverpercent % of covered pixels, or pixels over --fail > failpercent %,\n"
      "or any pixel over --hardfail; WARNING if pixels over --warn > warnpercent %; PASS otherwise.\n"
      "Exit codes: 0 pass, 1 warning, 2 failure, 3 size mismatch, 4 file, scene or GL error, 5 usage error.");
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin', .gltf/.glb files or directories")->required();
  add_cpu_options(*cmd, a->o);
  add_mesa_options(*cmd, a->o);
  add_view_options(*cmd, a->o);
  cmd->add_option("--against", a->against, "Mesa interpolation: smooth | noperspective (default: noperspective for affine, else smooth)")
      ->check(CLI::IsMember({"smooth", "noperspective"}))->group("Mesa reference");
  cmd->add_option("--cameras", a->cameras, "all (default camera and every scene camera) | scene | default | N")
      ->capture_default_str()->group("View");
  cmd->add_option("--fail", a->t.fail, "LSB; a pixel fails above this")->capture_default_str()->group("Thresholds");
  cmd->add_option("--failpercent", a->t.failpercent, "% of covered pixels allowed to fail")->capture_default_str()->group("Thresholds");
  cmd->add_option("--hardfail", a->t.hardfail, "LSB; any pixel above fails the case (default: off)")->group("Thresholds");
  cmd->add_option("--warn", a->t.warn, "LSB; a pixel warns above this")->capture_default_str()->group("Thresholds");
  cmd->add_option("--warnpercent", a->t.warnpercent, "% of covered pixels allowed to warn")->capture_default_str()->group("Thresholds");
  cmd->add_option("--coverpercent", a->t.coverpercent, "% of covered pixels allowed to differ in coverage")
      ->capture_default_str()->group("Thresholds");
  cmd->add_flag("--bounds", a->bounds,
                "Judge each pixel against the model's analytic error bound: thresholds become fail + floor(bound)")
      ->group("Thresholds");
  cmd->add_option("--out", a->out, "Write DIR/<case>/{cpu,mesa,diff_xN,heat,coverage}.png, result.json and DIR/results.json")
      ->group("Output");
  cmd->add_option("--json", a->json, "Write the summary JSON here")->group("Output");
  cmd->add_option("--junit", a->junit, "Write JUnit XML here, one test case per compared case")->group("Output");
  cmd->callback([&run, a] { run = [a] { return run_compare(*a); }; });
}

}  // namespace pcphong::cli
