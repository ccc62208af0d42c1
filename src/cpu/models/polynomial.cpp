#include "cpu/models/polynomial.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

void step_polynomial(const Poly& p, double t0, double dt, int begin, int end, bool reflect, float* out) {
  if (begin >= end) return;
  // In the reflected frame u = 1 - t runs backwards.
  const double u0 = reflect ? 1.0 - (t0 + begin * dt) : t0 + begin * dt;
  const double du = reflect ? -dt : dt;
  // The difference table comes from the coefficients, not from differences of nearby values:
  // those cancel, and an error of 1e-16 in the 4th difference grows like i^4/24, to 0.02 after
  // 4096 pixels. First q(i) = p(u0 + i du) = sum_k q_k i^k with
  // q_k = sum_j c_j C(j, k) u0^(j-k) du^k, then Delta^k q(0) = sum_m q_m k! S(m, k), S the
  // Stirling numbers of the second kind.
  static const double kBinomial[5][5] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}};
  static const double kFactorialStirling[5][5] = {{1}, {0, 1}, {0, 1, 2}, {0, 1, 6, 6}, {0, 1, 14, 36, 24}};  // k! S(m, k)
  double q[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k <= p.degree; ++k) {
    double duk = 1.0;
    for (int e = 0; e < k; ++e) duk *= du;
    for (int j = k; j <= p.degree; ++j) q[k] += p.c[j] * kBinomial[j][k] * std::pow(u0, j - k) * duk;
  }
  double d[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k <= p.degree; ++k)
    for (int m = k; m <= p.degree; ++m) d[k] += q[m] * kFactorialStirling[m][k];
  for (int i = begin; i < end; ++i) {
    const double v = reflect ? 1.0 - d[0] : d[0];
    out[i] = float(std::clamp(v, 0.0, 1.0));
    for (int k = 0; k < p.degree; ++k) d[k] += d[k + 1];
  }
}

}  // namespace pcphong
