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

// Perspective-correct t_w at screen parameter t, paper eq. 4 multiplied through by Z_A Z_B
// (models/exact.cpp): t / Z_B / ((1 - t) / Z_A + t / Z_B), from the ends' screen-linear 1/Z.
inline float exact_tw(float t, float oow_a, float oow_b) {
  const float b = t * oow_b;
  return b / ((1.0f - t) * oow_a + b);
}

// Beyond the span's ends. Coverage comes from the snapped vertices and the span's ends from the
// unsnapped edges, so a covered pixel centre may lie beyond an end: t_v < 0 or t_v > 1, on a
// small or thin triangle by much of its width. There GL's plane equations extrapolate, and so
// does exact; an approximation is defined on [0, 1] only, and clamping it there made every
// approximation, newton included, 3-9 LSB off Mesa on pixels where exact was within 1 LSB (a
// sliver mesh of strongly varying normals). So beyond the ends every t_w model but affine takes
// eq. 4, extrapolated, and a model's error is its approximation's own, on [0, 1]. NaN counts as
// beyond (eq. 4 keeps it NaN, as exact does).
inline bool beyond_span_ends(float tv) { return !(tv >= 0.0f && tv <= 1.0f); }

// An approximation's t_w at a pixel: its value `approximation`, clamped to [0, 1], within the
// span's ends; eq. 4 beyond them (beyond_span_ends).
inline float approximation_tw(float approximation, float tv, float oow_a, float oow_b) {
  if (beyond_span_ends(tv)) return exact_tw(tv, oow_a, oow_b);
  return approximation < 0.0f ? 0.0f : approximation > 1.0f ? 1.0f : approximation;
}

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
  // The span's own t_v in float (SpanParams::offset0, inv_length) and its ends' 1/w, for the
  // pixels beyond its ends (beyond_span_ends).
  float offset0 = 0, inv_length = 0, oow_a = 0, oow_b = 0;
  // Whether the span's first and last pixels, and so all between (t_v is monotone in the pixel),
  // lie within its ends: then no pixel needs the test.
  bool within_ends = false;
};

// Pixel i's t_w: t_i in double, Horner's rule from the leading coefficient, each multiply and add
// rounded (no fusing), clamped to [0, 1], rounded to float; eq. 4 beyond the span's ends. Each pixel is evaluated on its own, so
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
  if (!s.within_ends) {
    const float tv = (s.offset0 + float(i)) * s.inv_length;  // span_tv (tw_model.h)
    if (beyond_span_ends(tv)) return exact_tw(tv, s.oow_a, s.oow_b);
  }
  return float(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v);
}

}  // namespace pcphong
