#include "cpu/models/polynomial_model.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

double evaluate(const PolynomialFamily& f, double tv, double h) {
  if (!f.second || tv <= 0.5) return f.first(h)(tv);
  return f.second(h)(tv);
}

BoundTable make_bound_table(const PolynomialFamily& f) {
  return BoundTable([&f](double tv, double h) { return evaluate(f, tv, h); });
}

FillResult fill_polynomial(const PolynomialFamily& f, const BoundTable& table, const SpanParams& s, float* tw) {
  const double h = span_h(s);
  const double bound = table.bound(h);
  if (!(bound < 1e30) || s.inv_length == 0.0f) return fill_exact_fallback(s, tw);
  const bool reflect = h < 1.0;
  const double g = reflect ? 1.0 / h : h;
  const double t0 = double(s.offset0) * s.inv_length, dt = s.inv_length;
  if (!f.second) {
    step_polynomial(f.first(g), t0, dt, 0, s.count, reflect, tw);
  } else {
    // Pixels [0, split) have t_v < 1/2. Reflected, they lie in the second half of the frame u = 1 - t_v.
    const int split = std::clamp(int(std::ceil((0.5 - t0) / dt)), 0, s.count);
    const Poly lower = f.first(g), upper = f.second(g);
    step_polynomial(reflect ? upper : lower, t0, dt, 0, split, reflect, tw);
    step_polynomial(reflect ? lower : upper, t0, dt, split, s.count, reflect, tw);
  }
  return {f.kernel, bound + overshoot_bound(s)};
}

}  // namespace pcphong
