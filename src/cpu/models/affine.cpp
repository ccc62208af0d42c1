#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// Classic screen-space Phong: t_w = t_v (the paper's starting point; eq. 6 gives its error).
// Matches GLSL noperspective.
class Affine final : public TwModel {
 public:
  std::string name() const override { return "affine"; }
  bool screen_linear() const override { return true; }
  void fill(const SpanParams& s, float* tw) const override {
    for (int i = 0; i < s.count; ++i) tw[i] = span_tv(s, i);
  }
};

}  // namespace

std::unique_ptr<TwModel> make_affine_model() { return std::make_unique<Affine>(); }

}  // namespace pcphong
