#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// Coarse shading along spans, the CPU's variable-rate shading: t_w is exact (paper eq. 4), but
// the lighting is computed at every N-th pixel of a span and at its last pixel only (the shading
// points), and between two of them the lit colour is interpolated linearly in t_w, that is
// perspective-correctly along the surface, as GL's `smooth` interpolates a colour:
//   c_i = c_k0 + s_i (c_k1 - c_k0),  s_i = (t_w,i - t_w,k0) / (t_w,k1 - t_w,k0),
// k0 = N floor(i / N), k1 = min(k0 + N, count - 1) (shade.h, ShadeContext::rate). One lighting in
// N pixels on long spans; a span shorter than kCoarseFrom (32) pixels is lit at every pixel.
// Where bounds are recorded, the span's segments' chord bound is added to its t_w's (shade.h,
// coarse_shading_bound; docs/shading-bound.md).
class Rate final : public TwModel {
 public:
  explicit Rate(int n) : n_(n) {}
  std::string name() const override { return "rate:" + std::to_string(n_); }
  int shading_rate() const override { return n_; }
  InlineTw inline_tw() const override { return InlineTw::Exact; }
  FillResult fill(const SpanParams& s, float* tw) const override { return fill_exact_fallback(s, tw); }

 private:
  int n_;
};

}  // namespace

std::unique_ptr<TwModel> make_rate_model(int n) { return std::make_unique<Rate>(n); }

}  // namespace pcphong
