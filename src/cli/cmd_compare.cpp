// pcphong compare SCENE|DIR ...: the CPU renderer against live Mesa, pixel by pixel.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "cli/compare_cases.h"
#include "cli/renderer_registry.h"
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
  std::string out, json, junit;
  bool bounds = false;
  CompareThresholds t;
};

int run_compare(const CompareArgs& a) {
  const bool builtin = is_builtin_cpu(a.o.renderer);
  if (builtin) check_model(a.o.render.model);
  parse_viewport(a.o.viewport, parse_size(a.o.size));
  const std::string against = !a.against.empty() ? a.against : builtin ? default_against(a.o.render.model) : "smooth";
  const CaseSettings settings{a.o, against, a.t, a.bounds, a.out};
  const std::vector<SceneSource> sources = resolve_scenes(a.scenes);
  const std::unique_ptr<Renderer> cpu = open_renderer(a.o.renderer, a.o.isolation), mesa = open_renderer("mesa", a.o.isolation);
  std::vector<CaseReport> cases;
  CaseFrames frames;
  int exit_code = kExitPass, unreadable = 0;
  for (const SceneSource& src : sources) {
    Scene scene;
    try {
      scene = load_scene(src);
    } catch (const SceneError& e) {
      std::cerr << "pcphong: " << e.what() << "\n";
      exit_code = kExitFileError;
      ++unreadable;
      continue;
    }
    print_warnings(scene);
    const std::vector<int> cams = resolve_cameras(a.o.camera, scene, src.name);
    for (int cam : cams) {
      cases.push_back(compare_case(scene, src.name, cam, cams.size() > 1, settings_for_scene(settings, scene, builtin), *cpu,
                                   *mesa, &frames));
      std::printf("%s\n", case_line(cases.back()).c_str());
      std::fflush(stdout);
    }
  }
  Verdict worst = Verdict::Pass;
  for (const CaseReport& c : cases) worst = std::max(worst, c.result.verdict);
  if (!a.out.empty()) write_text_file((fs::path(a.out) / "results.json").string(), summary_json(cases).dump(1) + "\n");
  if (!a.json.empty()) write_text_file(a.json, summary_json(cases).dump(1) + "\n");
  if (!a.junit.empty()) write_text_file(a.junit, junit_xml(cases));
  // The last line says the worst that happened: a scene that could not be read is an ERROR, even
  // when every case that ran passed.
  if (exit_code != kExitPass) {
    std::printf("ERROR: %d scene(s) could not be read\n", unreadable);
    return exit_code;
  }
  std::printf("%s\n", worst == Verdict::Pass ? "PASS" : worst == Verdict::Warning ? "WARNING" : "FAILURE");
  return worst == Verdict::Pass ? kExitPass : worst == Verdict::Warning ? kExitWarning : kExitFailure;
}

}  // namespace

void register_compare(CLI::App& app, Action& run) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Render with the CPU and with Mesa, compare pixel by pixel, give a verdict");
  set_footer(*cmd,
             "FAILURE if coverage mismatches > coverpercent % of covered pixels, or pixels over --fail > failpercent %,\n"
             "or any pixel over --hardfail; WARNING if pixels over --warn > warnpercent %; PASS otherwise.\n"
             "Exit codes: 0 pass, 1 warning, 2 failure, 3 size mismatch, 4 file, scene or GL error, 5 usage error.",
             {"pcphong compare builtin --model exact --out out/cmp --junit out/cmp.xml",
              "pcphong compare builtin --model plane --fail 0 --warn 0 --hardfail 0 --coverpercent 0   # the identity gate",
              "pcphong compare corridor --model cubic --bounds   # judged against the model's own error bound"});
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin', .gltf/.glb files or directories")->required();
  add_cpu_options(*cmd, a->o);
  add_renderer_options(*cmd, a->o);
  add_mesa_options(*cmd, a->o);
  a->o.camera.spec = "all";
  add_view_options(*cmd, a->o, false);
  cmd->add_option("--against", a->against, "Mesa's shading: smooth | noperspective | gouraud (default: noperspective for affine, gouraud for gouraud, else smooth)")
      ->check(CLI::IsMember(interp_names()))->group("Mesa reference");
  cmd->add_option("--fail", a->t.fail, "LSB; a pixel fails above this")->capture_default_str()->check(number(0, 255))->group("Thresholds");
  cmd->add_option("--failpercent", a->t.failpercent, "% of covered pixels allowed to fail")->capture_default_str()->check(number(0, 100))->group("Thresholds");
  cmd->add_option("--hardfail", a->t.hardfail, "LSB; any pixel above fails the case (default: off)")->check(number(0, 255))->group("Thresholds");
  cmd->add_option("--warn", a->t.warn, "LSB; a pixel warns above this")->capture_default_str()->check(number(0, 255))->group("Thresholds");
  cmd->add_option("--warnpercent", a->t.warnpercent, "% of covered pixels allowed to warn")->capture_default_str()->check(number(0, 100))->group("Thresholds");
  cmd->add_option("--coverpercent", a->t.coverpercent, "% of covered pixels allowed to differ in coverage")
      ->capture_default_str()->check(number(0, 100))->group("Thresholds");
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
