#include "cpu/models/polynomial.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

namespace {

constexpr int kLanes = 4;

// The per-pixel loop: D additions, one clamp, one conversion per pixel. A single difference
// table is one chain of dependent additions (4 cycles of latency per pixel); four interleaved
// tables, lane j stepping pixels j, j+4, ... by 4 du, run four chains side by side. D is a
// template parameter so that the updates unroll.
template <int D, int Lanes>
void run(double (*d)[5], int begin, int end, bool reflect, float* out) {
  const double sign = reflect ? -1.0 : 1.0, offset = reflect ? 1.0 : 0.0;
  int i = begin;
  for (; i + Lanes <= end; i += Lanes)
    for (int j = 0; j < Lanes; ++j) {
      const double v = offset + sign * d[j][0];
      out[i + j] = float(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
      for (int k = 0; k < D; ++k) d[j][k] += d[j][k + 1];
    }
  for (int j = 0; i < end; ++i, ++j) {
    const double v = offset + sign * d[j][0];
    out[i] = float(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
  }
}

// The difference table of p at u0 with step du, from the coefficients (see step_polynomial).
void difference_table(const Poly& p, double u0, double du, double* d) {
  static const double kBinomial[5][5] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}};
  static const double kFactorialStirling[5][5] = {{1}, {0, 1}, {0, 1, 2}, {0, 1, 6, 6}, {0, 1, 14, 36, 24}};  // k! S(m, k)
  double q[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k <= p.degree; ++k) {
    double duk = 1.0;
    for (int e = 0; e < k; ++e) duk *= du;
    double upow = 1.0;
    for (int j = k; j <= p.degree; ++j, upow *= u0) q[k] += p.c[j] * kBinomial[j][k] * upow * duk;
  }
  for (int k = 0; k < 5; ++k) d[k] = 0.0;
  for (int k = 0; k <= p.degree; ++k)
    for (int m = k; m <= p.degree; ++m) d[k] += q[m] * kFactorialStirling[m][k];
}

}  // namespace

void step_polynomial(const Poly& p, double t0, double dt, int begin, int end, bool reflect, float* out) {
  if (begin >= end) return;
  // In the reflected frame u = 1 - t runs backwards.
  const double u0 = reflect ? 1.0 - (t0 + begin * dt) : t0 + begin * dt;
  const double du = reflect ? -dt : dt;
  // The difference tables come from the coefficients, not from differences of nearby values:
  // those cancel, and an error of 1e-16 in the 4th difference grows like i^4/24, to 0.02 after
  // 4096 pixels. First q(i) = p(u0 + i du) = sum_k q_k i^k with
  // q_k = sum_j c_j C(j, k) u0^(j-k) du^k, then Delta^k q(0) = sum_m q_m k! S(m, k), S the
  // Stirling numbers of the second kind.
  // Short spans (most spans of small triangles) take one chain: four tables cost more to set up
  // than they save.
  double d[kLanes][5];
  const bool wide = end - begin >= 4 * kLanes;
  const int lanes = wide ? kLanes : 1;
  for (int j = 0; j < lanes; ++j) difference_table(p, u0 + j * du, lanes * du, d[j]);
  switch (p.degree * 2 + (wide ? 1 : 0)) {
    case 2: run<1, 1>(d, begin, end, reflect, out); break;
    case 3: run<1, kLanes>(d, begin, end, reflect, out); break;
    case 4: run<2, 1>(d, begin, end, reflect, out); break;
    case 5: run<2, kLanes>(d, begin, end, reflect, out); break;
    case 6: run<3, 1>(d, begin, end, reflect, out); break;
    case 7: run<3, kLanes>(d, begin, end, reflect, out); break;
    case 8: run<4, 1>(d, begin, end, reflect, out); break;
    default: run<4, kLanes>(d, begin, end, reflect, out); break;
  }
}

}  // namespace pcphong
