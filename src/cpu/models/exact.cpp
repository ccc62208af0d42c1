#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

#include <cmath>

namespace pcphong {

// Perspective-correct t_w, paper eq. 4:
//   t_w = Z_A t_v / (Z_B - t_v (Z_B - Z_A))
// multiplied through by 1/(Z_A Z_B) so that it needs the screen-linear 1/Z only:
//   t_w = t_v / Z_B / ((1 - t_v) / Z_A + t_v / Z_B)
// One division per pixel: what llvmpipe does (ANCHORS.md) and what GLSL smooth specifies.
void fill_exact(const SpanParams& s, float* tw, int begin, int end) {
  for (int i = begin; i < end; ++i) tw[i] = exact_tw(span_tv(s, i), s.oow_a, s.oow_b);
}

FillResult fill_exact_fallback(const SpanParams& s, float* tw) {
  fill_exact(s, tw, 0, s.count);
  return {Kernel::Exact, float_rounding(span_h(s))};
}

namespace {

class Exact final : public TwModel {
 public:
  std::string name() const override { return "exact"; }
  InlineTw inline_tw() const override { return InlineTw::Exact; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    fill_exact(s, tw, 0, s.count);
    return {Kernel::Exact, float_rounding(span_h(s))};
  }
};

}  // namespace

std::unique_ptr<TwModel> make_exact_model() { return std::make_unique<Exact>(); }

}  // namespace pcphong
