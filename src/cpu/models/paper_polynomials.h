// The paper's three approximations of t_w(t_v) for h = Z_B / Z_A, with the coefficients of
// METHOD.md (corrected), and the forms the extracted text prints, kept to document the errata.
#pragma once
#include "cpu/models/polynomial.h"

namespace pcphong {

// Quadratic through t_v = 0, 1/2, 1:  a = 2(h-1)/(h+1), b = (3-h)/(h+1), c = 0.
Poly paper_quadratic(double h);

// Piecewise quadratic, nodes 0, 1/4, 1/2 on [0, 1/2] and 1/2, 3/4, 1 on [1/2, 1]:
//   [0, 1/2]: a = 8(h-1)/((h+1)(3h+1)),  b = 2(h+3)/((h+1)(3h+1)),  c = 0
//   [1/2, 1]: a = 8h(h-1)/((h+1)(h+3)),  b = 2h(9-5h)/((h+1)(h+3)),  c = 3(h-1)^2/((h+1)(h+3))
Poly paper_piecewise_first(double h);
Poly paper_piecewise_second(double h);

// Cubic through t_v = 0, 1/3, 2/3, 1:
//   a = 9(h-1)^2/((2h+1)(h+2)),  b = -9(h-1)(h-2)/((2h+1)(h+2)),  c = (2h^2-4h+11)/((2h+1)(h+2)),  d = 0
Poly paper_cubic(double h);

// As printed (errata, README): eq. 5 with the sign of (h - 1) reversed; the first-half b without
// its factor 2 Z_A; the second half over (Z_B+Z_A)(3Z_B+Z_A) instead of (Z_B+Z_A)(Z_B+3Z_A).
double printed_eq5(double tv, double h);
Poly printed_piecewise_first(double h);
Poly printed_piecewise_second(double h);

}  // namespace pcphong
