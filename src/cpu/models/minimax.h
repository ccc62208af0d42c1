// Minimax polynomials for t_w: for a span ratio h, the degree-D polynomial with p(0) = 0 and
// p(1) = 1 that minimises max |p - t_w| over [0, 1] (Remez exchange; not in the paper).
#pragma once
#include "cpu/models/polynomial.h"
#include "cpu/models/polynomial_model.h"

namespace pcphong {

// The best polynomial for this h >= 1, degree 2 to 4, by the Remez exchange algorithm. Writing
// p(t) = t + t(1-t) q(t) keeps the ends exact, and since t_w - t = t(1-t) r(t) with
// r(t) = (1-h)/(h - t(h-1)), the error is t(1-t) (r - q): a weighted minimax problem for q.
// `levelled_error`, if given, receives the equioscillation level |E|.
Poly remez_minimax(int degree, double h, double* levelled_error = nullptr);

// The tabulated family: coefficients computed at h = 10^(k/32) and interpolated linearly in log h.
Poly minimax_poly(int degree, double h);

// The family and its bound table, degree 2 to 4, built on first use.
const PolynomialFamily& minimax_family(int degree);
const BoundTable& minimax_bounds(int degree);

}  // namespace pcphong
