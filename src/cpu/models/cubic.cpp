#include "cpu/models/paper_polynomials.h"
#include "cpu/models/polynomial_model.h"

namespace pcphong {

// The paper's cubic (METHOD.md 3): t_w ~ a t_v^3 + b t_v^2 + c t_v through t_v = 0, 1/3, 2/3, 1.
const PolynomialFamily& cubic_family() {
  static const PolynomialFamily family{Kernel::Cubic, paper_cubic, {}};
  return family;
}

std::unique_ptr<TwModel> make_cubic_model() {
  static const BoundTable table = make_bound_table(cubic_family());
  return std::make_unique<PolynomialModel>("cubic", cubic_family(), table);
}

}  // namespace pcphong
