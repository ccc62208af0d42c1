// The paper's error claims, measured: for each model and h, the largest error of its t_w over a
// span under several measures, and whether each of the paper's figures holds.
#pragma once
#include <string>
#include <vector>

namespace pcphong {

struct ErrorRow {
  std::string model;
  double h = 1;
  // For the polynomial models, the polynomial itself in double, with no fallback; for the others,
  // the model as the renderer runs it.
  double max_abs = 0;        // max |p - t_w| over the span
  double max_rel = 0;        // max |p - t_w| / t_w, t_v > 0
  double max_angle_deg = 0;  // normal swinging through 90 degrees: max angle between p's and t_w's
  double max_diffuse_lsb = 0;  // that normal lit head-on at t_v = 0: max 8-bit change of N.L
  double rendered_abs = 0;   // max|t_w - exact| as the renderer computes it (fallbacks included)
  std::string used;          // the computation the renderer used at this h (a fallback shows here)
};

// Measures `model` on one span of `pixels` pixel centres from t_v = 0 to 1 with Z_A = 1, Z_B = h,
// against eq. 5 in double: the raw polynomial where the model is one, and the renderer's float
// implementation.
ErrorRow measure_model(const std::string& model, double h, int pixels);

struct PaperClaim {
  std::string model;
  double h;
  double claimed;  // a fraction: 0.01 is the paper's "1 %"
};
// The figures of METHOD.md: piecewise 1 %, 4 %, 8 %, 13 % and cubic 0.64 %, 2.9 %, 6.3 %, 10.6 %
// at h = 2, 3, 4, 5 ("maximal relative error", measure unstated).
std::vector<PaperClaim> paper_claims();

// The whole table and the claims checked, as Markdown (what `pcphong error-table` prints).
std::string error_table_markdown(const std::vector<double>& hs, const std::vector<std::string>& models, int pixels);

}  // namespace pcphong
