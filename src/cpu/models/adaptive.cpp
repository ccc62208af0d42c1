#include <cmath>
#include <cstdio>

#include "cpu/models/tw_model.h"
#include "cpu/shade.h"

namespace pcphong {
namespace {

// adaptive[:TOL] — per span, the cheapest pair of a t_w computation and a shading rate whose bounds
// together stay within TOL LSB.
// - t_w is exact (eq. 4), computed inline by the shade stage, on every span. On a span that is
//   interpolated between lit points, the division is one in a vector of pixels beside a lighting
//   in eight or more; the linear step (t_w = t_v between exact ends) saved nothing there and its
//   choice cost more: a colour sensitivity per span (cpu/sensitivity.h) and the array fill() writes
//   took 6 % of corridor's frame at 1080p for the 0.3 % the division costs (perf, this Zen 5,
//   2026-12-23). The exact t_w's float rounding is its only error: all of TOL is left to shading.
// - A span of kCoarseFrom (32) pixels or more is then lit at the points its chord bound allows
//   within TOL (shading_plan.h, cpu/chord_bound.h) and the lit colour interpolated in t_w between
//   them; where bounds are recorded the pixels get the exact t_w's bound plus the shading's.
// - A shorter span is lit at every pixel: choosing there (a sensitivity, a bound and a polynomial a
//   span) cost more than the division it could save: spheres at 1080p drew in 14.3 ms against
//   exact's 7.5 when its short spans chose among linear, minimax:2, minimax:3 and exact (perf,
//   this Zen 5, 2026-12-23).
class Adaptive final : public TwModel {
 public:
  explicit Adaptive(double tolerance) : tolerance_(tolerance) {}
  std::string name() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, "adaptive:%g", tolerance_);
    return buf;
  }
  float chord_tolerance() const override { return float(tolerance_); }
  InlineTw inline_tw() const override { return InlineTw::Exact; }
  FillResult fill(const SpanParams& s, float* tw) const override { return fill_exact_fallback(s, tw); }

 private:
  double tolerance_;
};

}  // namespace

std::unique_ptr<TwModel> make_adaptive_model(double tolerance_lsb) { return std::make_unique<Adaptive>(tolerance_lsb); }

}  // namespace pcphong
