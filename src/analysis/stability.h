// The stability sweep: procedurally built scenes at the numerical extremes (depth ranges, clipping,
// degenerate and huge geometry, NaN input), each drawn by every model, by the double-precision
// reference path and by Mesa, and checked.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/renderer.h"

namespace pcphong {

struct StabilityCase {
  std::string name;
  std::string description;
  std::function<Scene()> scene;
  ViewportSize size{320, 240};
  ViewportRect viewport{};  // zero size: the whole framebuffer
};

const std::vector<StabilityCase>& stability_cases();

struct ModelOutcome {
  std::string model;
  double max_vs_double = 0;    // max 8-bit error against the double-precision exact render
  double max_vs_mesa = 0;      // max 8-bit error against Mesa smooth
  double over_bound_percent = 0;  // pixels beyond fail + floor(bound) against Mesa, % of covered
  bool finite = true;          // no NaN or Inf in the framebuffer
};

struct StabilityResult {
  std::string name;
  double h_median = 1, h_max = 1;
  std::size_t covered = 0;            // pixels Mesa or the CPU drew
  double coverage_mismatch_percent = 0;  // exact against Mesa
  double float_drift_lsb = 0;         // exact float against exact double, max 8-bit error
  bool mesa_finite = true;
  std::vector<ModelOutcome> models;
  bool pass = false;
  std::string why;  // the first failed check, empty when passing
};

// The models every case is drawn with.
const std::vector<std::string>& stability_models();

StabilityResult run_stability_case(const StabilityCase& c, Renderer& cpu, Renderer& mesa);

}  // namespace pcphong
