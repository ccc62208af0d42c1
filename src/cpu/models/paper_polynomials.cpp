#include "cpu/models/paper_polynomials.h"

namespace pcphong {

namespace {
Poly quadratic(double a, double b, double c) {
  Poly p;
  p.degree = 2;
  p.c[0] = c;
  p.c[1] = b;
  p.c[2] = a;
  return p;
}
}  // namespace

Poly paper_quadratic(double h) { return quadratic(2 * (h - 1) / (h + 1), (3 - h) / (h + 1), 0.0); }

Poly paper_piecewise_first(double h) {
  const double d = (h + 1) * (3 * h + 1);
  return quadratic(8 * (h - 1) / d, 2 * (h + 3) / d, 0.0);
}

Poly paper_piecewise_second(double h) {
  const double d = (h + 1) * (h + 3);
  return quadratic(8 * h * (h - 1) / d, 2 * h * (9 - 5 * h) / d, 3 * (h - 1) * (h - 1) / d);
}

Poly paper_cubic(double h) {
  const double d = (2 * h + 1) * (h + 2);
  Poly p;
  p.degree = 3;
  p.c[3] = 9 * (h - 1) * (h - 1) / d;
  p.c[2] = -9 * (h - 1) * (h - 2) / d;
  p.c[1] = (2 * h * h - 4 * h + 11) / d;
  return p;
}

double printed_eq5(double tv, double h) { return tv / (h - tv * (1 - h)); }

Poly printed_piecewise_first(double h) {
  const double d = (h + 1) * (3 * h + 1);  // Z_A = 1
  return quadratic(8 * (h - 1) / d, (3 + h) / d, 0.0);
}

Poly printed_piecewise_second(double h) {
  const double d = (h + 1) * (3 * h + 1);
  return quadratic(-8 * h * (1 - h) / d, 2 * (9 - 5 * h) * h / d, 3 * (1 - h) * (1 - h) / d);
}

}  // namespace pcphong
