// Stage 5, interpolate: the t_w models. A model turns the screen parameter t_v of each pixel of a
// span into the surface parameter t_w (METHOD.md). Each model is one small file in this folder with
// its formula and the paper's equation number above it; the registry in tw_model.cpp names them.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpu/models/polynomial.h"

namespace pcphong {

// One span, as a model sees it. Pixel i (0 <= i < count) has t_v = (offset0 + i) * inv_length.
// Z_A = 1 / oow_a and Z_B = 1 / oow_b are the eye depths at the span's ends (w_clip), so the
// paper's ratio is h = Z_B / Z_A = oow_a / oow_b.
struct SpanParams {
  float offset0 = 0.0f;     // pixels from end A to the first pixel centre
  float inv_length = 0.0f;  // 1 / (x_B - x_A); 0 for a span of no length
  int count = 0;
  float oow_a = 1.0f, oow_b = 1.0f;
  // Colour error in 8-bit LSB per unit of t_w error on this span (cpu/sensitivity.h); only
  // computed for models that ask for it (adaptive).
  float sensitivity = 0.0f;
};

inline double span_h(const SpanParams& s) { return double(s.oow_a) / double(s.oow_b); }

// A t_w simple enough for the shade stage to evaluate per pixel itself, a vector of pixels at a
// time, when nothing else reads the span's t_w array (no span statistics, no error bounds): the
// exact formula (exact_tw), t_w = t_v, or the span's polynomial (TwModel::span_polynomial,
// polynomial.h). The values are the ones fill() writes, to the bit.
enum class InlineTw { None, Exact, Linear, Polynomial };

// The computation a span was actually given, for statistics and error bounds.
enum class Kernel { Exact, Affine, Linear, Quadratic, Piecewise, Cubic, Subdiv, Newton, Minimax2, Minimax3, Minimax4, Plane };
constexpr int kKernelCount = 12;
const char* kernel_name(Kernel k);

struct FillResult {
  Kernel kernel = Kernel::Exact;
  // Upper bound of |t_w(model) - t_w(exact)| over the span's pixels within its ends, float
  // rounding included (error_bounds.h); beyond them every model but affine is exact's t_w.
  double tw_error_bound = 0.0;
};

class TwModel {
 public:
  virtual ~TwModel() = default;
  virtual std::string name() const = 0;
  // True for the classic screen-space model: edges and clipping are then screen-linear too, as
  // GLSL noperspective is.
  virtual bool screen_linear() const { return false; }
  // True for the plane models: the shade stage takes the varyings from the triangle's plane
  // equations (setup.h, PlaneT) as llvmpipe does, not from t_w along the span. Their fill() still
  // writes the t_w they are equivalent to, for statistics and bounds.
  virtual bool uses_planes() const { return false; }
  // True for gouraud: the vertex stage lights the vertices (cpu/vertex_lighting.h) and the shade
  // stage writes the interpolated colour without lighting.
  virtual bool lights_vertices() const { return false; }
  // N for rate:N: the shade stage lights every N-th pixel of a span and its last, and interpolates
  // the lit colour between them (shade.h, ShadeContext::rate); 1: every pixel.
  virtual int shading_rate() const { return 1; }
  // TOL for adaptive:TOL: the shade stage chooses each long span's shading points within TOL LSB
  // (shade.h, ShadeContext::chord_tolerance); 0: every pixel lit.
  virtual float chord_tolerance() const { return 0.0f; }
  // Whether the recorded bound covers the model's whole error: not for gouraud, whose bound is its
  // t_w's while its lighting's deviation from an interpolated colour is not bounded. rate:N's and
  // adaptive's shading is bounded by the shade stage (cpu/chord_bound.h).
  bool bound_covers_shading() const { return !lights_vertices(); }
  // Whether the shade stage may compute this model's t_w itself instead of calling fill().
  virtual InlineTw inline_tw() const { return InlineTw::None; }
  // For InlineTw::Polynomial: the span's polynomial, or false after writing the span's t_w to `tw`
  // as fill() would (spans where the model does not use a polynomial).
  virtual bool span_polynomial(const SpanParams& s, SpanPolynomial& out, float* tw) const {
    (void)out;
    fill(s, tw);
    return false;
  }
  // Writes t_w for the span's count pixels. Approximations keep it within [0, 1] between the
  // span's ends; beyond them (pixel centres that coverage reaches past the ends) every model but
  // affine takes eq. 4, extrapolated as GL's plane equations are (polynomial.h, beyond_span_ends),
  // and affine extrapolates t_v, as noperspective does.
  virtual FillResult fill(const SpanParams& span, float* tw) const = 0;
};

struct UnknownModel : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Parses a model name: exact, affine, quadratic, piecewise, cubic, subdiv:N, newton, minimax:D,
// adaptive[:TOL], plane, plane-noperspective, gouraud, rate:N. Throws UnknownModel.
std::unique_ptr<TwModel> make_model(const std::string& name);
// The names `--models all` stands for.
std::vector<std::string> model_names();

// Clamp to [0, 1] with comparisons (std::fmin/fmax keep NaN rules that stop vectorization).
inline float clamp01(float v) { return v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v; }

// The pixel's screen parameter, shared by every model.
inline float span_tv(const SpanParams& s, int i) { return (s.offset0 + float(i)) * s.inv_length; }

// Whether every pixel of the span lies within its ends (polynomial.h, beyond_span_ends): t_v is
// monotone in the pixel, so its first and last tell. Then no pixel needs the test.
inline bool span_within_ends(const SpanParams& s) {
  return s.count > 0 && !beyond_span_ends(span_tv(s, 0)) && !beyond_span_ends(span_tv(s, s.count - 1));
}

// An approximation's span of t_w made final: clamped to [0, 1] within the span's ends, eq. 4
// beyond them (approximation_tw), the test per pixel only when the span reaches beyond an end.
inline void finish_approximation(const SpanParams& s, float* tw) {
  if (span_within_ends(s)) {
    for (int i = 0; i < s.count; ++i) tw[i] = clamp01(tw[i]);
  } else {
    for (int i = 0; i < s.count; ++i) tw[i] = approximation_tw(tw[i], span_tv(s, i), s.oow_a, s.oow_b);
  }
}

// Exact t_w for pixels [begin, end) of the span (paper eq. 4).
void fill_exact(const SpanParams& s, float* tw, int begin, int end);
// The approximations' fallback: exact, extrapolated beyond the ends as exact is, with its bound.
FillResult fill_exact_fallback(const SpanParams& s, float* tw);

// One factory per model file.
std::unique_ptr<TwModel> make_exact_model();
std::unique_ptr<TwModel> make_affine_model();
std::unique_ptr<TwModel> make_quadratic_model();
std::unique_ptr<TwModel> make_piecewise_model();
std::unique_ptr<TwModel> make_cubic_model();
std::unique_ptr<TwModel> make_subdiv_model(int n);
std::unique_ptr<TwModel> make_newton_model();
std::unique_ptr<TwModel> make_minimax_model(int degree);
std::unique_ptr<TwModel> make_adaptive_model(double tolerance_lsb);
std::unique_ptr<TwModel> make_plane_model(bool perspective);
std::unique_ptr<TwModel> make_gouraud_model();
std::unique_ptr<TwModel> make_rate_model(int n);

}  // namespace pcphong
