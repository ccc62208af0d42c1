#include "analysis/trade.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include "analysis/timing.h"
#include "compare/compare.h"
#include "core/lighting.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

std::size_t drawn(const Image& im) {
  std::size_t n = 0;
  for (std::uint8_t c : im.covered) n += c;
  return n;
}

// Per-pixel rates, and speed against the exact model's time when there is one.
void finish_rows(std::vector<TradeRow>& rows, double exact_ms = 0) {
  for (TradeRow& r : rows) {
    if (r.shaded_pixels && r.median_ms > 0) {
      r.mpixels_per_s = double(r.shaded_pixels) / (r.median_ms * 1e3);
      r.ns_per_pixel = r.median_ms * 1e6 / double(r.shaded_pixels);
    }
    r.speed_vs_exact = exact_ms > 0 && r.median_ms > 0 ? exact_ms / r.median_ms : 0.0;
  }
}

// The row's frame times, from the interleaved timing.
void set_times(TradeRow& r, const TimedRenderer& t) {
  const FrameTimes f = summarize(t.ms);
  r.median_ms = f.median;
  r.min_ms = f.min;
  r.max_ms = f.max;
}

// Every model is judged against the correct image, Mesa smooth: for affine that is the price of
// ignoring perspective (against noperspective it matches, see compare).
void set_errors(TradeRow& r, const Image& smooth, const Image& im) {
  const CompareResult c = compare_images(smooth, im, {});
  r.max_lsb = c.max_error;
  r.percent_over_1 = c.percent(c.over_fail);
  r.psnr = c.psnr;
  for (std::size_t k = 0; k < kRequiredLsb.size(); ++k) {
    CompareThresholds t;
    t.fail = kRequiredLsb[k];
    const CompareResult w = compare_images(smooth, im, t);
    r.percent_within[k] = 100.0 - w.percent(w.over_fail + w.coverage_mismatches);
  }
}

// One more, untimed render of a model for its span statistics and per-pixel bounds.
void set_statistics(TradeRow& r, Renderer& cpu, const Scene& scene, const View& view, RenderOptions o, const Image& smooth) {
  SpanStats stats;
  o.span_stats = &stats;
  o.record_bounds = true;
  const Image counted = cpu.render(scene, view, o);
  r.shaded_pixels = drawn(counted);
  const CompareResult judged = compare_images(smooth, counted, {}, &counted.error_bound_lsb);
  r.percent_over_bound = judged.percent(judged.over_fail);
  r.bound_covers_shading = make_model(o.model)->bound_covers_shading();
  std::vector<float> bounds;
  for (std::size_t p = 0; p < counted.pixel_count(); ++p)
    if (counted.covered[p]) bounds.push_back(counted.error_bound_lsb[p]);
  if (!bounds.empty()) {
    std::sort(bounds.begin(), bounds.end());
    r.median_bound_lsb = bounds[bounds.size() / 2];
    r.max_bound_lsb = bounds.back();
  }
  std::size_t spans = 0;
  for (std::size_t k : stats.kernel_spans) spans += k;
  for (int k = 0; k < kKernelCount; ++k)
    r.kernel_share[std::size_t(k)] = spans ? double(stats.kernel_spans[std::size_t(k)]) / double(spans) : 0.0;
}

}  // namespace

std::vector<TradeRow> measure_trade(const Scene& scene, const std::string& scene_name, const View& view,
                                    const TradeOptions& opt, Renderer& cpu, Renderer& mesa) {
  RenderOptions base;
  base.threads = opt.threads;
  base.renderer_options = opt.renderer_options;
  // Both sides' fast path (an RGBA8 target): the comparison reads 8-bit colour. A blending scene
  // is drawn in float on both, since llvmpipe's 8-bit blend is not modelled (shade.h, blend_over).
  base.colour8 = !scene_blends(scene);
  // The rows: Mesa, then a plug-in's one row (its own renderer, judged as every model is), or each
  // model of the built-in renderer with exact edges (and with the model's own, when asked).
  std::vector<TradeRow> rows(1);
  std::vector<TimedRenderer> timed{{&mesa, base, {}, {}}};
  rows[0].model = "mesa";
  const bool plugin = cpu.name() != "cpu";
  if (plugin) {
    rows.emplace_back().model = cpu.name();
    timed.push_back({&cpu, base, {}, {}});
  } else {
    for (const std::string& model : opt.models) {
      const bool linear = make_model(model)->screen_linear();
      const bool approximate = model != "exact" && !linear;
      for (int pass = 0; pass < (approximate && opt.both_edge_modes ? 2 : 1); ++pass) {
        RenderOptions o = base;
        o.model = model;
        o.exact_edges = pass == 0;
        TradeRow& r = rows.emplace_back();
        r.model = model;
        r.edges = linear ? "-" : pass == 0 ? "exact" : "model";
        timed.push_back({&cpu, o, {}, {}});
      }
    }
  }
  // All rows' renderers draw in turn, frame by frame, so that their times are comparable on a
  // machine whose pace changes (analysis/timing.h).
  time_interleaved(timed, scene, view, opt.repeat);
  const Image& smooth = timed[0].last;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].scene = scene_name;
    if (rows[k].edges.empty()) rows[k].edges = "-";
    set_times(rows[k], timed[k]);
    rows[k].shaded_pixels = drawn(timed[k].last);
  }
  rows[0].renderer = smooth.metadata.at("gl_renderer") + ", Mesa " + smooth.metadata.at("mesa_version");
  if (plugin) {
    set_errors(rows[1], smooth, timed[1].last);
    finish_rows(rows);
    return rows;
  }
  SpanStats h_stats;
  {
    RenderOptions o = base;
    o.span_stats = &h_stats;
    cpu.render(scene, view, o);
  }
  const HDistribution h = h_distribution(h_stats);
  double exact_ms = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].h = h;
    if (k == 0) continue;
    set_statistics(rows[k], cpu, scene, view, timed[k].options, smooth);
    set_errors(rows[k], smooth, timed[k].last);
    if (rows[k].model == "exact") exact_ms = rows[k].median_ms;
  }
  finish_rows(rows, exact_ms);
  return rows;
}

std::vector<SceneRequirement> scene_requirements(const std::vector<TradeRow>& rows) {
  std::vector<SceneRequirement> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && rows[i].scene == rows[i - 1].scene) continue;  // a scene's rows are together
    for (std::size_t k = 0; k < kRequiredLsb.size(); ++k) {
      SceneRequirement q{rows[i].scene, kRequiredLsb[k], "", 0, 0, true};
      const TradeRow* best = nullptr;
      for (std::size_t j = i; j < rows.size() && rows[j].scene == rows[i].scene; ++j) {
        const TradeRow& r = rows[j];
        const bool meets = r.model != "mesa" && r.percent_within[k] >= kRequiredPercent &&
                           (!r.bound_covers_shading || r.percent_over_bound == 0);
        if (meets && (!best || r.median_ms < best->median_ms)) best = &r;
      }
      if (best) {
        q.model = best->model + (best->edges == "model" ? " (edges too)" : "");
        q.speed_vs_exact = best->speed_vs_exact;
        q.percent_within = best->percent_within[k];
        q.bound_checked = best->bound_covers_shading;
      }
      out.push_back(q);
    }
  }
  return out;
}

std::string machine_description() {
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + date;
}

}  // namespace pcphong
