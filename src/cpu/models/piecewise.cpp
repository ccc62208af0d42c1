#include "cpu/models/paper_polynomials.h"
#include "cpu/models/polynomial_model.h"

namespace pcphong {

// The paper's piecewise quadratic (METHOD.md 2): one quadratic through t_v = 0, 1/4, 1/2 and one
// through 1/2, 3/4, 1, coefficients corrected (errata in the README).
const PolynomialFamily& piecewise_family() {
  static const PolynomialFamily family{Kernel::Piecewise, paper_piecewise_first, paper_piecewise_second};
  return family;
}

std::unique_ptr<TwModel> make_piecewise_model() {
  static const BoundTable table = make_bound_table(piecewise_family());
  return std::make_unique<PolynomialModel>("piecewise", piecewise_family(), table);
}

}  // namespace pcphong
