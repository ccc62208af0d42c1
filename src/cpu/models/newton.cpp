#include <algorithm>
#include <cmath>

#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// newton — no division per pixel. Eq. 4's denominator D(t) = (1 - t)/Z_A + t/Z_B is linear in
// t_v; its reciprocal is carried from pixel to pixel and refined by one Newton step,
//   r_i = r_{i-1} (2 - D_i r_{i-1}),   t_w = t_v r_i / Z_B,
// starting from one real division at the span's first pixel.
// Bound: with rho = |D_i - D_{i-1}| / D_{i-1} <= R = (max(h, 1/h) - 1) dt, the relative error
// e_i of r_i satisfies |e_i| = (e_{i-1} + rho + e_{i-1} rho)^2, so |e_i| <= 2 R^2 for all i as
// long as R <= 0.1 ((1 + 2R + 2R^2)^2 <= 2 there); t_w <= 1 turns it into an absolute error.
// Spans with R > 0.1 (fewer than ~10 pixels per unit of h - 1) take the exact division.
class Newton final : public TwModel {
 public:
  std::string name() const override { return "newton"; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    const double h = span_h(s);
    const double r_max = (std::max(h, 1.0 / h) - 1.0) * s.inv_length;
    if (!(r_max <= 0.1) || s.count == 0) return fill_exact_fallback(s, tw);
    if (span_within_ends(s)) chain<false>(s, tw);
    else chain<true>(s, tw);
    return {Kernel::Newton, 2.0 * r_max * r_max + float_rounding(h) + overshoot_bound(s)};
  }

 private:
  // The reciprocal's chain; kBeyond: some pixel lies beyond the span's ends (eq. 4 there).
  template <bool kBeyond>
  static void chain(const SpanParams& s, float* tw) {
    auto store = [&s](float w, float t) { return kBeyond ? approximation_tw(w, t, s.oow_a, s.oow_b) : clamp01(w); };
    float t = span_tv(s, 0);
    float r = 1.0f / ((1.0f - t) * s.oow_a + t * s.oow_b);
    tw[0] = store(t * s.oow_b * r, t);
    for (int i = 1; i < s.count; ++i) {
      t = span_tv(s, i);
      const float d = (1.0f - t) * s.oow_a + t * s.oow_b;
      r = r * (2.0f - d * r);
      tw[i] = store(t * s.oow_b * r, t);
    }
  }
};

}  // namespace

std::unique_ptr<TwModel> make_newton_model() { return std::make_unique<Newton>(); }

}  // namespace pcphong
