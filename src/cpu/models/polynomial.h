// Polynomials in t_v for the t_w models: power basis, exact evaluation in double, and a span's
// polynomial as the shade stage evaluates it per pixel.
#pragma once

namespace pcphong {

// p(t) = c[0] + c[1] t + ... + c[degree] t^degree, degree <= 4.
struct Poly {
  double c[5] = {0, 0, 0, 0, 0};
  int degree = 0;
  double operator()(double t) const {
    double v = 0;
    for (int k = degree; k >= 0; --k) v = v * t + c[k];
    return v;
  }
};

// The exact perspective-correct parameter for span ratio h = Z_B / Z_A (METHOD.md eq. 5,
// corrected): t_w = t_v / (h - t_v (h - 1)).
inline double exact_tw(double tv, double h) { return tv / (h - tv * (h - 1.0)); }

// One span's t_w as polynomials in t_v: piece[0] for pixels [0, split), piece[1] for the rest
// (one piece: split = count), both of one degree (the lower padded with zero coefficients). With
// `reflect`, pixel i's value is 1 - p(1 - t_i): the model for h < 1 is the model for 1/h seen
// from the other end.
struct SpanPolynomial {
  double c[2][5] = {};
  int degree = 0;
  int split = 0;
  bool reflect = false;
  double t0 = 0, dt = 0;  // t_i = t0 + i dt
};

// Pixel i's t_w: t_i in double, Horner's rule from the leading coefficient, each multiply and add
// rounded (no fusing), clamped to [0, 1], rounded to float. Each pixel is evaluated on its own, so
// a vector of pixels (cpu/shade_wide.cpp) computes the same values whatever its width: forward
// differences stepped by as many chains as lanes would round differently for each target width
// (and one chain is a serial dependence of D additions a pixel, which is what the scalar code used
// to step, 1.7-3.3 ns a pixel).
inline float span_polynomial_tw(const SpanPolynomial& s, int i) {
  const double* c = s.c[i < s.split ? 0 : 1];
  double t = s.t0 + double(i) * s.dt;
  if (s.reflect) t = 1.0 - t;
  double v = c[s.degree];
  for (int k = s.degree - 1; k >= 0; --k) v = v * t + c[k];
  if (s.reflect) v = 1.0 - v;
  return float(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
}

}  // namespace pcphong
