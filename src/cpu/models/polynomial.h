// Polynomials in t_v for the t_w models: power basis, exact evaluation in double, and stepping
// across a span by forward differences (additions only per pixel).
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

// Writes p(t_i) for pixels i in [begin, end), t_i = t0 + i dt, by forward differences in double
// (degree additions per pixel; in float the accumulated rounding reached 4e-5 on 640-pixel spans,
// enough to move a 1-LSB boundary at exponent 128). With `reflect`, writes 1 - p(1 - t_i) instead:
// the model for h < 1 is the model for 1/h seen from the other end. Values are clamped to [0, 1].
void step_polynomial(const Poly& p, double t0, double dt, int begin, int end, bool reflect, float* out);

}  // namespace pcphong
