// Error bounds of the t_w models: for each, the largest |t_w(model) - t_w(exact)| over a span as a
// function of h, tabulated by sampling, so that the adaptive model and the conformance tests can
// rely on them. The paper gives no bounds of its own; these are the project's.
#pragma once
#include <functional>
#include <vector>

namespace pcphong {

// Float rounding of the per-pixel evaluation, included in every bound. t_v = (offset + i) / length
// is rounded to within 2 ulp (1.2e-7 for t_v <= 1), and dt_w/dt_v <= g = max(h, 1/h) carries that
// into t_w; the few roundings of the formula itself add about 2.4e-7. Doubled for margin:
// 2.4e-7 (g + 2). tests/test_models.cpp checks it on random spans.
double float_rounding(double h);

struct SpanParams;

// Pixel centres may lie beyond the span's ends (coverage uses snapped vertices, the ends unsnapped
// ones; polynomial.h, beyond_span_ends). Those pixels take eq. 4 in every model, but subdiv's
// anchors and newton's reciprocal chain start at the span's first pixel, so the pixels within the
// ends inherit what eq. 4 extrapolated there: at most g times the overshoot in t_v.
double overshoot_bound(const SpanParams& s);

// Linear interpolation of t_w between exact span ends: max_t |t_v - t_w| = (sqrt(h)-1)/(sqrt(h)+1),
// at t_v = sqrt(h)/(sqrt(h)+1) (from d/dt (t - t_w) = 0), the same for h and 1/h.
double linear_error_bound(double h);

// A model's t_w(t) for h >= 1, in double (h < 1 is the same model reflected, polynomial.h).
using Approximation = std::function<double(double tv, double h)>;

// Bounds on h in [1, kMaxH], kPerDecade intervals per decade. Each interval's entry is the
// largest error over 7 values of h in it (ends and midpoint included) and 2049 values of t_v in
// [0, 1], plus 5 % and the float rounding; the error is smooth in both, and the 5 % covers what
// the samples miss (checked against 16x denser sampling in t and random h in
// tests/test_models.cpp; with 4 values of h and 2 % it did not hold for minimax:4, whose
// coefficients are interpolated between table nodes). An interval where the approximation is not
// monotone in t_v, or leaves [0, 1], is marked unusable: there the model falls back to exact.
class BoundTable {
 public:
  static constexpr double kMaxH = 1e6;
  static constexpr int kPerDecade = 32;
  explicit BoundTable(const Approximation& f);
  // +infinity where unusable or beyond kMaxH; h and 1/h share a bound. Includes float_rounding(h).
  double bound(double h) const;
  bool usable(double h) const { return bound(h) < 1e30; }

 private:
  std::vector<double> bound_;
};

// Interval index of max(h, 1/h) in a BoundTable, or -1 beyond kMaxH.
int bound_interval(double h);
// The h at the lower end of interval k (10^(k / kPerDecade)).
double interval_start(int k);

}  // namespace pcphong
