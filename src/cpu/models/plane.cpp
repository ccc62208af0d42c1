#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// llvmpipe's own formulation of interpolation (MESA.md, "Interpolation"; GL 4.6 core spec.
// 14.6.1, eq. 14.9 and its screen-linear form): the triangle's setup computes plane equations of
// a/w and of 1/w (PlaneT, cpu/setup.h), and each pixel evaluates them and multiplies by the
// reciprocal:  a = plane_{a/w}(x, y) * (1 / plane_{1/w}(x, y)).
// It is the paper's eq. 4 evaluated from the triangle rather than along the span, and with
// llvmpipe's rounding it is the harness's zero-noise baseline against Mesa `smooth`.
// `plane-noperspective` is its twin for GLSL noperspective: a = plane_a(x, y), with screen-linear
// edges and clipping like `affine`.
// fill() gives the t_w these are equivalent to (exact, or t_v), for span statistics and bounds;
// the shade stage does not read it.
class Plane final : public TwModel {
 public:
  explicit Plane(bool perspective) : perspective_(perspective) {}
  std::string name() const override { return perspective_ ? "plane" : "plane-noperspective"; }
  bool screen_linear() const override { return !perspective_; }
  bool uses_planes() const override { return true; }
  InlineTw inline_tw() const override { return perspective_ ? InlineTw::Exact : InlineTw::Linear; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    if (perspective_) {
      fill_exact(s, tw, 0, s.count);
      return {Kernel::Plane, float_rounding(span_h(s))};
    }
    for (int i = 0; i < s.count; ++i) tw[i] = span_tv(s, i);
    return {Kernel::Plane, linear_error_bound(span_h(s))};
  }

 private:
  bool perspective_;
};

}  // namespace

std::unique_ptr<TwModel> make_plane_model(bool perspective) { return std::make_unique<Plane>(perspective); }

}  // namespace pcphong
