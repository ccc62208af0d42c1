#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// Classic screen-space Phong: t_w = t_v (the paper's starting point; eq. 6 gives its error).
// With this model the edges and the clipper are screen-linear too: it matches GLSL noperspective.
// Its bound is that of linear interpolation against the exact t_w of the span (error_bounds.h),
// which does not cover the edges' own error.
class Affine final : public TwModel {
 public:
  std::string name() const override { return "affine"; }
  bool screen_linear() const override { return true; }
  InlineTw inline_tw() const override { return InlineTw::Linear; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    for (int i = 0; i < s.count; ++i) tw[i] = span_tv(s, i);
    return {Kernel::Affine, linear_error_bound(span_h(s))};
  }
};

}  // namespace

std::unique_ptr<TwModel> make_affine_model() { return std::make_unique<Affine>(); }

}  // namespace pcphong
