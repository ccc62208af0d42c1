#include "cpu/models/polynomial_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcphong {

double evaluate(const PolynomialFamily& f, double tv, double h) {
  if (!f.second || tv <= 0.5) return f.first(h)(tv);
  return f.second(h)(tv);
}

BoundTable make_bound_table(const PolynomialFamily& f) {
  return BoundTable([&f](double tv, double h) { return evaluate(f, tv, h); });
}

bool span_polynomial(const PolynomialFamily& f, const BoundTable& table, const SpanParams& s, SpanPolynomial& out) {
  const double h = span_h(s);
  if (!table.usable(h) || s.inv_length == 0.0f) return false;
  out.reflect = h < 1.0;
  const double g = out.reflect ? 1.0 / h : h;
  out.t0 = double(s.offset0) * s.inv_length;
  out.dt = s.inv_length;
  out.offset0 = s.offset0;
  out.inv_length = s.inv_length;
  out.oow_a = s.oow_a;
  out.oow_b = s.oow_b;
  out.within_ends = span_within_ends(s);
  Poly lower = f.first(g), upper = lower;
  out.split = s.count;
  if (f.second) {
    // Pixels [0, split) have t_v < 1/2. Reflected, they lie in the second half of the frame u = 1 - t_v.
    upper = f.second(g);
    out.split = std::clamp(int(std::ceil((0.5 - out.t0) / out.dt)), 0, s.count);
    if (out.reflect) std::swap(lower, upper);
  }
  out.degree = std::max(lower.degree, upper.degree);
  for (int k = 0; k <= out.degree; ++k) {
    out.c[0][k] = k <= lower.degree ? lower.c[k] : 0.0;
    out.c[1][k] = k <= upper.degree ? upper.c[k] : 0.0;
  }
  return true;
}

FillResult fill_polynomial(const PolynomialFamily& f, const BoundTable& table, const SpanParams& s, float* tw) {
  SpanPolynomial p;
  if (!span_polynomial(f, table, s, p)) return fill_exact_fallback(s, tw);
  for (int i = 0; i < s.count; ++i) tw[i] = span_polynomial_tw(p, i);
  return {f.kernel, table.bound(span_h(s))};
}

}  // namespace pcphong
