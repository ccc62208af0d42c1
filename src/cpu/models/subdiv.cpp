#include <algorithm>
#include <cmath>

#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// subdiv:N — exact t_w (eq. 4) every N pixels and at the span's last pixel, linear between: one
// division per N pixels, as TinyGL (N = 8) and Quake (N = 16) do for texture coordinates.
// Bound: linear interpolation over a sub-span of width N dt in t_v errs by at most
// (N dt)^2 / 8 max|t_w''|, and |t_w''| = 2h(h-1)/(h - t(h-1))^3 peaks at 2h(h-1) (h >= 1; h < 1
// mirrors), so the error is at most (N dt)^2 h (h - 1) / 4, and never more than the whole
// span's linear error.
class Subdiv final : public TwModel {
 public:
  explicit Subdiv(int n) : n_(n) {}
  std::string name() const override { return "subdiv:" + std::to_string(n_); }
  FillResult fill(const SpanParams& s, float* tw) const override {
    if (s.count == 0) return {Kernel::Subdiv, float_rounding(span_h(s))};
    for (int i = 0; i < s.count; i += n_) fill_exact(s, tw, i, i + 1);
    const int last = s.count - 1;
    fill_exact(s, tw, last, last + 1);
    for (int a = 0; a < last; a += n_) {
      const int b = std::min(a + n_, last);
      const float step = (tw[b] - tw[a]) / float(b - a);
      for (int i = a + 1; i < b; ++i) tw[i] = tw[a] + float(i - a) * step;
    }
    finish_approximation(s, tw);
    return {Kernel::Subdiv, bound(s)};
  }

 private:
  double bound(const SpanParams& s) const {
    const double h = span_h(s), g = std::max(h, 1.0 / h), w = n_ * double(s.inv_length);
    return std::min(w * w * g * (g - 1.0) / 4.0 + float_rounding(h), linear_error_bound(h)) + overshoot_bound(s);
  }
  int n_;
};

}  // namespace

std::unique_ptr<TwModel> make_subdiv_model(int n) { return std::make_unique<Subdiv>(n); }

}  // namespace pcphong
