#include "cpu/models/paper_polynomials.h"
#include "cpu/models/polynomial_model.h"

namespace pcphong {

// The paper's quadratic (METHOD.md 1): t_w ~ a t_v^2 + b t_v through t_v = 0, 1/2, 1, with
// a = 2(h-1)/(h+1), b = (3-h)/(h+1). p'(0) = b < 0 for h > 3: the polynomial dips below 0 and
// the bound table marks h > 3 unusable, where the model falls back to exact.
const PolynomialFamily& quadratic_family() {
  static const PolynomialFamily family{Kernel::Quadratic, paper_quadratic, {}};
  return family;
}

std::unique_ptr<TwModel> make_quadratic_model() {
  static const BoundTable table = make_bound_table(quadratic_family());
  return std::make_unique<PolynomialModel>("quadratic", quadratic_family(), table);
}

}  // namespace pcphong
