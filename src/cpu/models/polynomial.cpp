#include "cpu/models/polynomial.h"

#include <algorithm>

namespace pcphong {

void step_polynomial(const Poly& p, double t0, double dt, int begin, int end, bool reflect, float* out) {
  if (begin >= end) return;
  // In the reflected frame u = 1 - t runs backwards.
  const double u0 = reflect ? 1.0 - (t0 + begin * dt) : t0 + begin * dt;
  const double du = reflect ? -dt : dt;
  // Difference table from p at u0, u0 + du, ..., u0 + degree du.
  double d[5];
  for (int k = 0; k <= p.degree; ++k) d[k] = p(u0 + k * du);
  for (int order = 1; order <= p.degree; ++order)
    for (int k = p.degree; k >= order; --k) d[k] -= d[k - 1];
  for (int i = begin; i < end; ++i) {
    const double v = reflect ? 1.0 - d[0] : d[0];
    out[i] = float(std::clamp(v, 0.0, 1.0));
    for (int k = 0; k < p.degree; ++k) d[k] += d[k + 1];
  }
}

}  // namespace pcphong
