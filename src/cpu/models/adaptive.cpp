#include <cmath>

#include "cpu/models/error_bounds.h"
#include "cpu/models/minimax.h"
#include "cpu/models/tw_model.h"
#include "cpu/shade.h"

namespace pcphong {
namespace {

// adaptive[:TOL] — per span, the cheapest pair of a t_w computation and a shading rate whose bounds
// together stay within TOL LSB.
// - The t_w: the cheapest computation whose t_w bound (error_bounds.h) times the span's colour
//   sensitivity (cpu/sensitivity.h) is within TOL, in the order
//     linear (t_w = t_v between exact ends) -> minimax:2 -> minimax:3 -> exact;
//   on a span the shade stage may shade coarsely (kCoarseFrom pixels or more) only linear or
//   exact, within TOL / 2: the lighting it saves there is worth more than a division, and the
//   interpolation between points needs a t_w that rises with the pixel.
// - The shading: the shade stage lights such a span at the points its chord bound allows within
//   what the t_w left of TOL (shading_plan.h, cpu/chord_bound.h).
// A span whose normals and positions barely change, or whose h is close to 1, takes the linear
// step; a highlight on a grazing plane takes the division. The choice costs one table look-up
// and a few multiplications per candidate per span.
class Adaptive final : public TwModel {
 public:
  // The minimax tables are built here, when the model is made, as make_minimax_model builds them,
  // not inside the first frame's first span.
  explicit Adaptive(double tolerance) : tolerance_(tolerance) {
    for (int degree : {2, 3}) {
      families_[degree] = &minimax_family(degree);
      bounds_[degree] = &minimax_bounds(degree);
    }
  }
  std::string name() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, "adaptive:%g", tolerance_);
    return buf;
  }
  bool needs_sensitivity() const override { return true; }
  float chord_tolerance() const override { return float(tolerance_); }
  FillResult fill(const SpanParams& s, float* tw) const override { return fill_as(choose(s), s, tw); }
  // The minimax spans' polynomials are evaluated by the shade stage; linear and exact spans are
  // written by fill_as.
  InlineTw inline_tw() const override { return InlineTw::Polynomial; }
  bool span_polynomial(const SpanParams& s, SpanPolynomial& out, float* tw) const override {
    const int choice = choose(s);
    if (choice != kLinear && choice != kExact && pcphong::span_polynomial(*families_[choice], *bounds_[choice], s, out))
      return true;
    fill_as(choice, s, tw);
    return false;
  }

 private:
  static constexpr int kLinear = 1, kExact = 0;  // else the minimax degree, 2 or 3
  int choose(const SpanParams& s) const {
    const double h = span_h(s), sens = s.sensitivity;
    if (s.count >= kCoarseFrom) return linear_error_bound(h) * sens <= 0.5 * tolerance_ ? kLinear : kExact;
    if (linear_error_bound(h) * sens <= tolerance_) return kLinear;
    for (int degree : {2, 3})
      if (bounds_[degree]->bound(h) * sens <= tolerance_) return degree;
    return kExact;
  }
  FillResult fill_as(int choice, const SpanParams& s, float* tw) const {
    switch (choice) {
      case kLinear:
        for (int i = 0; i < s.count; ++i) tw[i] = span_tv(s, i);
        finish_approximation(s, tw);
        return {Kernel::Linear, linear_error_bound(span_h(s))};
      case kExact:
        return fill_exact_fallback(s, tw);
      default:
        return fill_polynomial(*families_[choice], *bounds_[choice], s, tw);
    }
  }

  double tolerance_;
  // The minimax tables by degree (2, 3), looked up once: their call_once on every span was 1.5 %
  // of corridor's frame (perf).
  const PolynomialFamily* families_[4] = {};
  const BoundTable* bounds_[4] = {};
};

}  // namespace

std::unique_ptr<TwModel> make_adaptive_model(double tolerance_lsb) { return std::make_unique<Adaptive>(tolerance_lsb); }

}  // namespace pcphong
