// pcphong bench: the CPU renderer (each model) and llvmpipe timed in one run, per scene, camera
// and thread count, after a warm-up; context creation, shader compilation, uploads and scene
// loading are outside the timed frames on both sides (their frame_ms, core/renderer.h).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/timing.h"
#include "analysis/trade.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/compare_cases.h"
#include "cli/renderer_registry.h"
#include "cpu/shade_wide.h"
#include "io/image_io.h"

namespace pcphong::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct BenchArgs {
  std::vector<std::string> scenes;
  std::string size = "1920x1080";
  std::string threads = "1,2";
  std::string models = "exact";
  CameraChoice camera{"scene"};
  int repeat = 5;
  std::string json, out;
  std::string renderer = "cpu";
  std::vector<std::string> renderer_options;
  IsolationFlags isolation;
};

// A stage time the renderer reported, or -1 when it reports none (a plug-in need not).
double stage_ms(const Image& frame, const char* key) {
  const auto it = frame.metadata.find(key);
  return it == frame.metadata.end() ? -1.0 : std::stod(it->second);
}

std::string metadata_or(const Image& frame, const char* key, const char* fallback) {
  const auto it = frame.metadata.find(key);
  return it == frame.metadata.end() ? fallback : it->second;
}

int run_bench(const BenchArgs& a) {
  const ViewportSize size = parse_size(a.size);
  std::vector<int> thread_counts;
  for (const std::string& t : split_list(a.threads)) {
    const int n = std::atoi(t.c_str());
    if (n < 1 || n > 64) throw UsageError("--threads: '" + t + "' is not a thread count from 1 to 64");
    thread_counts.push_back(n);
  }
  // A plug-in has no t_w models of ours: one row per thread count, under its own name.
  const bool builtin = is_builtin_cpu(a.renderer);
  const std::vector<std::string> models = builtin ? split_list(a.models) : std::vector<std::string>{""};
  if (builtin)
    for (const std::string& m : models) check_model(m);
  open_renderer(a.renderer, a.isolation, true);  // a plug-in that cannot be loaded fails before any timing
  json rows = json::array();
  std::printf("| scene | camera | threads | model | ms (median) | min-max | ratio | x 1 thread | Mpx/s | set-up ms | "
              "raster+shade ms | peak MB | SIMD | llvmpipe ms (LP_NUM_THREADS) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const SceneSource& src : resolve_scenes(a.scenes)) {
    const Scene scene = load_scene(src);
    print_warnings(scene);
    for (int cam : resolve_cameras(a.camera, scene, src.name)) {
      const View view = make_view(scene, cam, size, {}, a.camera.aspect_policy());
      const std::string camera = camera_label(cam);
      for (int threads : thread_counts) {
        // llvmpipe and every model drawn in turn, frame by frame (analysis/timing.h): each ratio
        // is the median of a frame's time over the llvmpipe frame drawn beside it.
        int lp = 0;
        const auto mesa = make_llvmpipe_fastest(scene, view, threads, a.repeat, lp);
        const auto cpu = open_renderer(a.renderer, a.isolation, true);
        // Above one thread each model is drawn on one thread as well, in the same rounds, so that
        // the threads' speed-up is, like the ratio, the median of a frame's time over the frame
        // drawn beside it: rows timed a minute apart can meet this VM at paces a third apart
        // (docs/findings.md), which a speed-up taken across rows mixed in.
        const bool one_thread_twin = threads > 1;
        const auto cpu_one = one_thread_twin ? open_renderer(a.renderer, a.isolation, true) : nullptr;
        std::vector<TimedRenderer> timed{{mesa.get(), llvmpipe_fastest_options(), {}, {}}};
        std::vector<std::string> labels;
        for (const std::string& name : models) {
          RenderOptions o;
          if (builtin) o.model = name;
          o.renderer_options = a.renderer_options;
          o.threads = threads;
          labels.push_back(render_label(*cpu, o));
          o.colour8 = true;  // the same target as llvmpipe's
          timed.push_back({cpu.get(), o, {}, {}});
          if (one_thread_twin) {
            o.threads = 1;
            timed.push_back({cpu_one.get(), o, {}, {}});
          }
        }
        time_interleaved(timed, scene, view, a.repeat);
        const FrameTimes m = summarize(timed[0].ms);
        const Image& mesa_frame = timed[0].last;
        const std::size_t per_model = one_thread_twin ? 2 : 1;
        for (std::size_t i = 0; i < labels.size(); ++i) {
          const std::size_t k = 1 + i * per_model;
          const Image& last = timed[k].last;
          const FrameTimes t = summarize(timed[k].ms);
          const double ratio = median_ratio(timed[k].ms, timed[0].ms);
          const double speedup = one_thread_twin ? median_ratio(timed[k + 1].ms, timed[k].ms) : 1.0;
          const std::string& model = labels[i];
          std::size_t shaded = 0;
          for (std::uint8_t c : last.covered) shaded += c;
          const double setup = stage_ms(last, "setup_ms"), raster = stage_ms(last, "raster_ms");
          const double transform = stage_ms(last, "transform_ms");
          const double clip_setup = setup >= 0 && transform >= 0 ? setup - transform : -1.0;
          const std::string simd = metadata_or(last, "simd", "-");
          const json row = {{"scene", src.name}, {"camera", camera}, {"threads", threads}, {"renderer", cpu->name()}, {"model", model},
                            {"median_ms", t.median}, {"min_ms", t.min}, {"max_ms", t.max}, {"ratio", ratio},
                            {"speedup_over_1_thread", speedup},
                            {"shaded_pixels", shaded}, {"mpixels_per_s", double(shaded) / t.median / 1000.0},
                            {"stages_ms", {{"transform_clip_setup", setup}, {"transform", transform},
                                           {"clip_setup", clip_setup}, {"raster_shade", raster}}},
                            {"peak_rss_mb", peak_rss_mb()}, {"simd", simd}, {"bands", metadata_or(last, "bands", "-")},
                            {"mesa", {{"median_ms", m.median}, {"min_ms", m.min}, {"max_ms", m.max},
                                      {"lp_num_threads", lp}, {"target", "RGBA8"},
                                      {"gl_renderer", mesa_frame.metadata.at("gl_renderer")}}}};
          rows.push_back(row);
          std::printf("| %s | %s | %d | %s | %.2f | %.2f-%.2f | %.3f | %.2fx | %.1f | %.2f | %.2f | %.0f | %s | %.2f (%d) |\n",
                      src.name.c_str(), camera.c_str(), threads, model.c_str(), t.median, t.min, t.max, ratio, speedup,
                      double(shaded) / t.median / 1000.0, setup, raster, peak_rss_mb(), simd.c_str(), m.median, lp);
          std::fflush(stdout);
        }
      }
    }
  }
  const json doc = {{"machine", machine_description()}, {"size", a.size}, {"repeat", a.repeat}, {"rows", rows},
                    {"command line", command_line()}};
  if (!a.json.empty()) write_text_file(a.json, doc.dump(1) + "\n");
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    write_text_file((fs::path(a.out) / "bench.json").string(), doc.dump(1) + "\n");
  }
  return kExitPass;
}

}  // namespace

void register_bench(CLI::App& app, Action& run) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the CPU renderer (each model) against llvmpipe in its fastest configuration");
  set_footer(*cmd, "",
             {"pcphong bench builtin --size 1920x1080 --threads 1,2 --json bench.json",
              "pcphong bench spheres --models exact,affine,newton --repeat 9",
              "pcphong bench builtin --renderer ./my_renderer.so --threads 1,2"});
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin', .gltf/.glb files or directories")->required();
  cmd->add_option("--size", a->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Comma-separated thread counts (both sides)")->capture_default_str();
  cmd->add_option("--models", a->models, "Comma-separated models")->capture_default_str();
  add_camera_options(*cmd, a->camera, false);
  cmd->add_option("--repeat", a->repeat, "Timed frames per row, after one warm-up")->capture_default_str()->check(whole_number(1, 1000));
  cmd->add_option("--json", a->json, "Write the rows as JSON here");
  cmd->add_option("--out", a->out, "Directory for bench.json");
  add_renderer_options(*cmd, a->renderer, a->renderer_options, a->isolation);
  cmd->callback([&run, a] { run = [a] { return run_bench(*a); }; });
}

}  // namespace pcphong::cli
