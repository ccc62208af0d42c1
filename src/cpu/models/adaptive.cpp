#include <cmath>
#include <cstdio>

#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"
#include "cpu/shade.h"

namespace pcphong {
namespace {

// adaptive[:TOL] — per span, the cheapest pair of a t_w computation and a shading rate whose bounds
// together stay within TOL LSB.
// - A span of kCoarseFrom (32) pixels or more takes the linear step (t_w = t_v between exact
//   ends) where its t_w bound (error_bounds.h) times the span's colour sensitivity
//   (cpu/sensitivity.h) is within TOL / 2, else the exact t_w (eq. 4); the shade stage then lights
//   it at the points its chord bound allows within what the t_w left of TOL (shading_plan.h,
//   cpu/chord_bound.h). The interpolation between points needs a t_w that rises with the pixel:
//   the minimax polynomials are not offered.
// - A shorter span is lit at every pixel and takes the exact t_w, computed inline by the shade
//   stage: choosing there (a sensitivity, a bound, a polynomial a span) cost more than the division
//   it could save: spheres at 1080p drew in 14.3 ms against exact's 7.5 when its short spans
//   chose among linear, minimax:2, minimax:3 and exact (perf, this Zen 5, 2026-12-23).
class Adaptive final : public TwModel {
 public:
  explicit Adaptive(double tolerance) : tolerance_(tolerance) {}
  std::string name() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, "adaptive:%g", tolerance_);
    return buf;
  }
  bool needs_sensitivity() const override { return true; }
  float chord_tolerance() const override { return float(tolerance_); }
  // Short spans' exact t_w inline; the long ones' the array (fill), which their shading reads.
  InlineTw inline_tw() const override { return InlineTw::Exact; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    if (s.count >= kCoarseFrom && linear_error_bound(span_h(s)) * s.sensitivity <= 0.5 * tolerance_) {
      for (int i = 0; i < s.count; ++i) tw[i] = span_tv(s, i);
      finish_approximation(s, tw);
      return {Kernel::Linear, linear_error_bound(span_h(s))};
    }
    return fill_exact_fallback(s, tw);
  }

 private:
  double tolerance_;
};

}  // namespace

std::unique_ptr<TwModel> make_adaptive_model(double tolerance_lsb) { return std::make_unique<Adaptive>(tolerance_lsb); }

}  // namespace pcphong
