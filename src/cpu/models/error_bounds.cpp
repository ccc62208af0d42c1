#include "cpu/models/error_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpu/models/polynomial.h"
#include "cpu/models/tw_model.h"

namespace pcphong {

double float_rounding(double h) { return 2.4e-7 * (std::max(h, 1.0 / h) + 2.0); }

double overshoot_bound(const SpanParams& s) {
  if (s.count == 0) return 0.0;
  const double first = span_tv(s, 0), last = span_tv(s, s.count - 1);
  const double over = std::max({0.0, -first, last - 1.0});
  const double h = span_h(s);
  return over > 0.0 ? 1.01 * std::max(h, 1.0 / h) * over : 0.0;
}

double linear_error_bound(double h) {
  const double r = std::sqrt(std::max(h, 1.0 / h));
  return (r - 1.0) / (r + 1.0) + float_rounding(h);
}

double interval_start(int k) { return std::pow(10.0, double(k) / BoundTable::kPerDecade); }

namespace {
constexpr int kLastInterval = 6 * BoundTable::kPerDecade - 1;  // log10(kMaxH) decades
static_assert(BoundTable::kMaxH == 1e6);
}  // namespace

// The interval whose start is the largest at or below g, found from log2 g estimated by its
// exponent and a linear mantissa (within 0.09, so within one interval) and then the intervals'
// starts: std::log10 per span was 6 % of an adaptive frame of small triangles (perf, 'spheres').
int bound_interval(double h) {
  static const std::vector<double> starts = [] {
    std::vector<double> v(kLastInterval + 2);
    for (int k = 0; k <= kLastInterval + 1; ++k) v[std::size_t(k)] = interval_start(k);
    return v;
  }();
  const double g = std::max(h, 1.0 / h);
  if (!(g <= BoundTable::kMaxH)) return -1;
  int e = 0;
  const double m = std::frexp(g, &e);  // g = m 2^e, m in [0.5, 1)
  const double log2g = double(e - 1) + (2.0 * m - 1.0);
  int k = std::clamp(int(log2g * 0.30102999566398120 * BoundTable::kPerDecade), 0, kLastInterval);
  while (k < kLastInterval && starts[std::size_t(k + 1)] <= g) ++k;
  while (k > 0 && starts[std::size_t(k)] > g) --k;
  return k;
}

BoundTable::BoundTable(const Approximation& f) {
  const int intervals = int(std::log10(kMaxH) * kPerDecade);
  constexpr int kT = 2049, kH = 7;
  bound_.assign(std::size_t(intervals), std::numeric_limits<double>::infinity());
  for (int k = 0; k < intervals; ++k) {
    const double h0 = interval_start(k), h1 = interval_start(k + 1);
    double worst = 0;
    bool usable = true;
    for (int j = 0; j < kH && usable; ++j) {
      const double h = h0 * std::pow(h1 / h0, double(j) / (kH - 1));
      double previous = -1e-12;
      for (int i = 0; i < kT; ++i) {
        const double t = double(i) / (kT - 1);
        const double v = f(t, h);
        if (!(v >= previous - 1e-12) || v < -1e-9 || v > 1 + 1e-9) {
          usable = false;
          break;
        }
        previous = v;
        worst = std::max(worst, std::abs(v - exact_tw(t, h)));
      }
    }
    if (usable) bound_[std::size_t(k)] = worst * 1.05;
  }
}

double BoundTable::bound(double h) const {
  const int k = bound_interval(h);
  return k < 0 ? std::numeric_limits<double>::infinity() : bound_[std::size_t(k)] + float_rounding(h);
}

}  // namespace pcphong
