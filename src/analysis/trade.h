// The speed-accuracy trade, measured: every model (and Mesa) on the same scene, size and view in
// one run, timed over repeats, with its error against Mesa smooth.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/renderer.h"
#include "cpu/span_stats.h"

namespace pcphong {

struct TradeRow {
  std::string scene, model;   // model "mesa" for the reference row
  std::string edges;          // "exact" or "model" (span ends from the model too); "-" for Mesa and affine
  std::string renderer;       // GL_RENDERER and Mesa version on the Mesa row; empty otherwise
  double median_ms = 0, min_ms = 0, max_ms = 0;
  std::size_t shaded_pixels = 0;  // pixels drawn in the final image (both renderers)
  double mpixels_per_s = 0, ns_per_pixel = 0, speed_vs_exact = 0;
  double max_lsb = 0, percent_over_1 = 0, psnr = 0;  // against Mesa smooth, for every model
  double median_bound_lsb = 0, max_bound_lsb = 0;   // per-pixel analytic bounds the model recorded
  HDistribution h;            // span ratios of this scene and view (same for every model)
  std::array<double, kKernelCount> kernel_share{};  // share of spans per computation actually used
  // % of covered pixels within each of kRequiredLsb of Mesa smooth (a pixel either side drew alone
  // is not within), and % beyond the model's recorded bound (compare_images' allowance).
  std::array<double, 4> percent_within{};
  double percent_over_bound = 0;
  // False where the recorded bound does not cover the model's shading (gouraud: its bound is its
  // t_w's): the verdict on it is the measured error alone.
  bool bound_covers_shading = true;
};

// The tolerances a scene's requirement is stated for (LSB of 8-bit colour against Mesa smooth).
constexpr std::array<double, 4> kRequiredLsb = {0.5, 1, 2, 4};
// A model meets a tolerance on a scene when this % of its covered pixels are within it, and none
// beyond its own bound (where the bound covers its shading).
constexpr double kRequiredPercent = 99.9;

// The cheapest model (least median time) that meets each tolerance on each scene, and its speed
// against exact; model empty where none does.
struct SceneRequirement {
  std::string scene;
  double lsb = 0;
  std::string model;
  double speed_vs_exact = 0, percent_within = 0;
  bool bound_checked = true;
};
std::vector<SceneRequirement> scene_requirements(const std::vector<TradeRow>& rows);

struct TradeOptions {
  std::vector<std::string> models;
  bool both_edge_modes = true;  // also time every approximation with approximate edges
  ViewportSize size{640, 480};
  int repeat = 5;
  int threads = 1;  // CPU renderer threads, and LP_NUM_THREADS for llvmpipe
  std::vector<std::string> renderer_options;  // a plug-in's settings (RenderOptions::renderer_options)
};

// Rows for one scene: Mesa first, then each model. `mesa` keeps its context across calls. `cpu` is
// the built-in renderer's C++ face (make_cpu_renderer: the rows carry its span statistics), or a
// plug-in, which gives one row of its own (named after it) instead of one per model.
std::vector<TradeRow> measure_trade(const Scene& scene, const std::string& scene_name, const View& view,
                                    const TradeOptions& options, Renderer& cpu, Renderer& mesa);

// A line about the machine, for every report: CPU model, cores, date.
std::string machine_description();

}  // namespace pcphong
