// pcphong trade: every model and Mesa on each scene, timed in one run, with errors and a plot.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "analysis/trade.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/renderer_registry.h"
#include "cpu/cpu_renderer.h"
#include "cpu/models/tw_model.h"
#include "io/image_io.h"
#include "report/trade_report.h"
#include "scene/gltf_io.h"

namespace pcphong::cli {

namespace {

namespace fs = std::filesystem;

struct TradeArgs {
  std::vector<std::string> scenes;
  std::string models = "all";
  std::string size = "640x480";
  std::string out = "out/trade";
  std::string edges = "both";
  int repeat = 5;
  int threads = 1;
  std::string renderer = "cpu";
  std::vector<std::string> renderer_options;
  IsolationFlags isolation;
};

std::vector<std::string> parse_models(const std::string& list) {
  if (list == "all") return model_names();
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string m; std::getline(in, m, ',');) {
    check_model(m);
    out.push_back(m);
  }
  if (std::find(out.begin(), out.end(), "exact") == out.end()) out.insert(out.begin(), "exact");  // the speed reference
  return out;
}

int run_trade(const TradeArgs& a) {
  TradeOptions opt;
  if (is_builtin_cpu(a.renderer)) opt.models = parse_models(a.models);
  opt.size = parse_size(a.size);
  opt.repeat = a.repeat;
  opt.threads = a.threads;
  opt.renderer_options = a.renderer_options;
  opt.both_edge_modes = a.edges == "both";
  const std::vector<SceneSource> sources = resolve_scenes(a.scenes);
  // llvmpipe reads its thread count when the context is made: the same count as the CPU renderer.
  setenv("LP_NUM_THREADS", std::to_string(a.threads).c_str(), 1);
  // The built-in renderer's C++ face gives the span statistics of its rows; a plug-in, one row.
  const std::unique_ptr<Renderer> cpu = is_builtin_cpu(a.renderer) ? make_cpu_renderer() : open_renderer(a.renderer, a.isolation, true),
                                  mesa = open_renderer("mesa", a.isolation, true);
  std::vector<TradeRow> rows;
  for (const SceneSource& src : sources) {
    const Scene scene = load_scene(src);
    print_warnings(scene);
    const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, opt.size);
    std::fprintf(stderr, "trade: %s ...\n", src.name.c_str());
    const std::vector<TradeRow> r = measure_trade(scene, src.name, view, opt, *cpu, *mesa);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  const std::string mesa_name = rows.empty() ? "" : rows.front().renderer + "; ";
  const std::string header = "Measured on " + machine_description() + "; " + mesa_name + std::to_string(opt.size.width) + "x" +
                             std::to_string(opt.size.height) + ", " + std::to_string(opt.repeat) + " timed repeats after one warm-up, " +
                             std::to_string(opt.threads) + " thread(s) for the CPU renderer and for llvmpipe (LP_NUM_THREADS). " +
                             "Times are frame times (each side: clear and draw into a framebuffer it keeps, 8-bit colour), comparable within this run only.";
  fs::create_directories(a.out);
  write_text_file((fs::path(a.out) / "trade.md").string(), trade_markdown(rows, header));
  write_text_file((fs::path(a.out) / "trade.csv").string(), trade_csv(rows));
  write_text_file((fs::path(a.out) / "trade.json").string(), trade_json(rows, header));
  write_text_file((fs::path(a.out) / "trade.svg").string(), trade_svg(rows));
  std::printf("%s", trade_markdown(rows, header).c_str());
  std::printf("\nWrote %s/trade.{md,csv,json,svg}\n", a.out.c_str());
  return kExitPass;
}

}  // namespace

void register_trade(CLI::App& app, Action& run) {
  auto a = std::make_shared<TradeArgs>();
  CLI::App* cmd = app.add_subcommand("trade", "Time every model and Mesa on each scene; error against Mesa; Pareto plot");
  set_footer(*cmd, "", {"pcphong trade builtin --repeat 9 --out out/trade",
                        "pcphong trade corridor --models exact,cubic,newton,adaptive --edges both"});
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin', .gltf/.glb files or directories")->required();
  cmd->add_option("--models", a->models, "Comma-separated models, or 'all'")->capture_default_str();
  cmd->add_option("--size", a->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--repeat", a->repeat, "Timed renders per model (after one warm-up)")->capture_default_str()->check(whole_number(1, 1000));
  cmd->add_option("--threads", a->threads, "Threads for the CPU renderer and for llvmpipe")->capture_default_str()->check(whole_number(1, 64));
  cmd->add_option("--edges", a->edges, "exact: span ends always exact; both: also each approximation on the edges")
      ->capture_default_str()->check(CLI::IsMember({"exact", "both"}));
  cmd->add_option("--out", a->out, "Directory for trade.md, trade.csv, trade.json, trade.svg")->capture_default_str();
  add_renderer_options(*cmd, a->renderer, a->renderer_options, a->isolation);
  cmd->callback([&run, a] { run = [a] { return run_trade(*a); }; });
}

}  // namespace pcphong::cli
