// pcphong scaling: frame time against pixel count and against triangle count, CPU and llvmpipe in
// one run (analysis/scaling.h); a table on stdout, scaling.json, scaling.md and scaling.svg in --out.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/scaling.h"
#include "analysis/trade.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/renderer_registry.h"
#include "io/image_io.h"

namespace pcphong::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ScalingArgs {
  std::string sizes = "256,512,1024,2048,4096", scenes = "corridor,spheres", triangles = "1000,10000,100000,1000000";
  std::string triangle_size = "1920x1080", model = "exact", out;
  int threads = 1, repeat = 5;
};

std::vector<int> positive_list(const std::string& option, const std::string& list, int max) {
  std::vector<int> out;
  for (const std::string& s : split_list(list)) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < 1 || v > max)
      throw UsageError(option + ": '" + s + "' is not a whole number from 1 to " + std::to_string(max));
    out.push_back(int(v));
  }
  return out;
}

int run_scaling(const ScalingArgs& a) {
  ScalingOptions o;
  o.sizes = positive_list("--sizes", a.sizes, 16384);
  o.pixel_scenes = split_list(a.scenes);
  o.triangle_counts = positive_list("--triangles", a.triangles, 20000000);
  o.triangle_size = parse_size(a.triangle_size);
  check_model(a.model);
  o.model = a.model;
  o.threads = a.threads;
  o.repeat = a.repeat;
  std::printf("Frame times, median of %d after a warm-up; CPU model %s, %d thread(s); llvmpipe RGBA8, fastest LP_NUM_THREADS\n",
              o.repeat, o.model.c_str(), o.threads);
  const auto cpu = make_renderer("cpu");
  const std::vector<ScalingRow> rows = measure_scaling(o, *cpu, [](const ScalingRow& r) {
    std::printf("%s %s %dx%d: %zu triangles, CPU %.2f ms, llvmpipe %.2f ms\n", r.sweep.c_str(), r.scene.c_str(), r.width,
                r.height, r.triangles, r.cpu_ms, r.llvmpipe_ms);
    std::fflush(stdout);
  });
  const std::string table = scaling_markdown(rows);
  std::printf("\n%s", table.c_str());
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    json j = json::array();
    for (const ScalingRow& r : rows)
      j.push_back({{"sweep", r.sweep}, {"scene", r.scene}, {"width", r.width}, {"height", r.height},
                   {"triangles", r.triangles}, {"shaded_pixels", r.shaded_pixels}, {"cpu_ms", r.cpu_ms},
                   {"cpu_setup_ms", r.cpu_setup_ms}, {"cpu_raster_ms", r.cpu_raster_ms}, {"llvmpipe_ms", r.llvmpipe_ms},
                   {"lp_num_threads", r.lp_num_threads}});
    const json doc = {{"machine", machine_description()}, {"model", o.model}, {"threads", o.threads},
                      {"repeat", o.repeat}, {"rows", j}, {"command line", command_line()}};
    write_text_file((fs::path(a.out) / "scaling.json").string(), doc.dump(1) + "\n");
    write_text_file((fs::path(a.out) / "scaling.md").string(), "Machine: " + machine_description() + "\n\n" + table);
    write_text_file((fs::path(a.out) / "scaling.svg").string(), scaling_svg(rows));
    std::printf("Wrote %s/scaling.{json,md,svg}\n", a.out.c_str());
  }
  return kExitPass;
}

}  // namespace

void register_scaling(CLI::App& app, Action& run) {
  auto a = std::make_shared<ScalingArgs>();
  CLI::App* cmd = app.add_subcommand("scaling", "Frame time against pixel count and triangle count, CPU and llvmpipe");
  set_footer(*cmd, "", {"pcphong scaling --out out/scaling",
                        "pcphong scaling --sizes 256,1024 --triangles 1000,100000 --repeat 3"});
  cmd->add_option("--sizes", a->sizes, "Square viewport sizes of the pixel sweep")->capture_default_str();
  cmd->add_option("--scenes", a->scenes, "Built-in scenes of the pixel sweep")->capture_default_str();
  cmd->add_option("--triangles", a->triangles, "Triangle counts of the sphere sweep")->capture_default_str();
  cmd->add_option("--triangle-size", a->triangle_size, "Viewport of the triangle sweep")->capture_default_str();
  cmd->add_option("--model", a->model, "CPU model")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Threads on both sides")->capture_default_str()->check(whole_number(1, 64));
  cmd->add_option("--repeat", a->repeat, "Timed frames per row, after one warm-up")->capture_default_str()->check(whole_number(1, 1000));
  cmd->add_option("--out", a->out, "Directory for scaling.json, scaling.md and scaling.svg");
  cmd->callback([&run, a] { run = [a] { return run_scaling(*a); }; });
}

}  // namespace pcphong::cli
