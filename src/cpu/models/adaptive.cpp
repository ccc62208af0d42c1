#include <cmath>

#include "cpu/models/error_bounds.h"
#include "cpu/models/minimax.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// adaptive[:TOL] — per span, the cheapest computation whose t_w bound (error_bounds.h) times the
// span's colour sensitivity (cpu/sensitivity.h) stays within TOL LSB, in the order
//   linear (t_w = t_v between exact ends) -> minimax:2 -> minimax:3 -> exact.
// A span whose normals and positions barely change, or whose h is close to 1, takes the linear
// step; a highlight on a grazing plane takes the division. The choice costs one table look-up
// and a few multiplications per candidate per span.
class Adaptive final : public TwModel {
 public:
  // The minimax tables are built here, when the model is made, as make_minimax_model builds them,
  // not inside the first frame's first span.
  explicit Adaptive(double tolerance) : tolerance_(tolerance) {
    for (int degree : {2, 3}) minimax_bounds(degree);
  }
  std::string name() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, "adaptive:%g", tolerance_);
    return buf;
  }
  bool needs_sensitivity() const override { return true; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    const double h = span_h(s), sens = s.sensitivity;
    const double overshoot = overshoot_bound(s);
    const double linear = linear_error_bound(h) + overshoot;
    if (linear * sens <= tolerance_) {
      for (int i = 0; i < s.count; ++i) tw[i] = clamp01(span_tv(s, i));
      return {Kernel::Linear, linear};
    }
    for (int degree : {2, 3}) {
      const BoundTable& table = minimax_bounds(degree);
      if ((table.bound(h) + overshoot) * sens <= tolerance_) return fill_polynomial(minimax_family(degree), table, s, tw);
    }
    return fill_exact_fallback(s, tw);
  }

 private:
  double tolerance_;
};

}  // namespace

std::unique_ptr<TwModel> make_adaptive_model(double tolerance_lsb) { return std::make_unique<Adaptive>(tolerance_lsb); }

}  // namespace pcphong
