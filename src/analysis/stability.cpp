#include "analysis/stability.h"

#include <algorithm>
#include <cmath>

#include "compare/compare.h"
#include "cpu/models/tw_model.h"
#include "cpu/span_stats.h"

namespace pcphong {
namespace {

bool all_finite(const Image& im) {
  for (const glm::vec4& p : im.rgba)  // empty for 8-bit colour, which is finite by construction
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a)) return false;
  for (float d : im.depth)
    if (!std::isfinite(d)) return false;
  return true;
}

}  // namespace

const std::vector<std::string>& stability_models() {
  static const std::vector<std::string> m = {"exact", "quadratic", "piecewise", "cubic", "subdiv:8",
                                             "newton", "minimax:3", "adaptive:0.5", "rate:8", "gouraud"};
  return m;
}

StabilityResult run_stability_case(const StabilityCase& c, Renderer& cpu, Renderer& mesa) {
  const Scene scene = c.scene();
  const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, c.size, c.viewport);
  StabilityResult r;
  r.name = c.name;
  RenderOptions o;
  const Image reference = mesa.render(scene, view, o);
  r.mesa_finite = all_finite(reference);
  // gouraud is held against its Mesa twin, the lighting in the vertex shader (Interp::Gouraud).
  RenderOptions g = o;
  g.interp = Interp::Gouraud;
  const Image gouraud_reference = mesa.render(scene, view, g);
  r.mesa_finite = r.mesa_finite && all_finite(gouraud_reference);
  RenderOptions d = o;
  d.precision = Precision::Double;
  const Image precise = cpu.render(scene, view, d);
  bool finite = all_finite(precise);
  SpanStats stats;
  for (const std::string& model : stability_models()) {
    RenderOptions m = o;
    m.model = model;
    m.record_bounds = true;
    if (model == "exact") m.span_stats = &stats;
    const Image im = cpu.render(scene, view, m);
    ModelOutcome out;
    out.model = model;
    out.finite = all_finite(im);
    finite = finite && out.finite;
    out.max_vs_double = compare_images(precise, im, {}).max_error;
    const bool twin = make_model(model)->lights_vertices();
    const CompareResult against = compare_images(twin ? gouraud_reference : reference, im, {}, &im.error_bound_lsb);
    out.max_vs_mesa = against.max_error;
    out.over_bound_percent = against.percent(against.over_fail);
    if (model == "exact") {
      r.covered = against.covered;
      // Pixels where the drawn side's depth ties the cleared far value are reported, not failed.
      r.coverage_mismatch_percent = against.percent(against.coverage_mismatches - against.depth_ties);
      r.float_drift_lsb = out.max_vs_double;
    }
    r.models.push_back(out);
  }
  const HDistribution h = h_distribution(stats);
  r.h_median = h.median;
  r.h_max = h.max;
  // The checks, in order: finite output, coverage as in the conformance bar, every model within
  // its bound against Mesa on all but the conformance bar's 0.01 % of pixels.
  const CompareThresholds bar;
  if (!finite) r.why = "NaN or Inf in a CPU framebuffer";
  else if (r.coverage_mismatch_percent > bar.coverpercent) r.why = "coverage differs from Mesa";
  else
    for (const ModelOutcome& m : r.models)
      if (m.over_bound_percent > bar.failpercent) {
        r.why = m.model + " exceeds its bound against Mesa";
        break;
      }
  r.pass = r.why.empty();
  return r;
}

}  // namespace pcphong
