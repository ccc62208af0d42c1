#include "cpu/models/minimax.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "cpu/models/error_bounds.h"
#include "cpu/models/polynomial_model.h"

namespace pcphong {
namespace {

double weight(double t) { return t * (1.0 - t); }
double target(double t, double h) { return (1.0 - h) / (h - t * (h - 1.0)); }

// Solves the n x n system a x = b (n <= 5) by Gaussian elimination with partial pivoting.
std::array<double, 5> solve(std::array<std::array<double, 6>, 5> a, int n) {
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    std::swap(a[c], a[pivot]);
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k <= n; ++k) a[r][k] -= f * a[c][k];
    }
  }
  std::array<double, 5> x{};
  for (int r = n - 1; r >= 0; --r) {
    double s = a[r][n];
    for (int k = r + 1; k < n; ++k) s -= a[r][k] * x[k];
    x[r] = s / a[r][r];
  }
  return x;
}

Poly to_power_basis(const std::array<double, 5>& q, int degree) {
  Poly p;
  p.degree = degree;
  p.c[1] = 1.0;
  for (int j = 0; j <= degree - 2; ++j) {
    p.c[j + 1] += q[j];
    p.c[j + 2] -= q[j];
  }
  return p;
}

double q_at(const std::array<double, 5>& q, int m, double t) {
  double v = 0;
  for (int j = m - 1; j >= 0; --j) v = v * t + q[j];
  return v;
}

}  // namespace

Poly remez_minimax(int degree, double h, double* levelled_error) {
  const int m = degree - 1;  // coefficients of q
  const int n = m + 1;       // unknowns (q and E) = reference points
  std::array<double, 5> q{};
  if (h - 1.0 < 1e-12) {
    if (levelled_error) *levelled_error = 0;
    return to_power_basis(q, degree);
  }
  std::vector<double> ref(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) ref[std::size_t(k)] = 0.5 - 0.5 * std::cos(M_PI * (k + 0.5) / n);
  constexpr int kGrid = 4001;
  double level = 0;
  for (int iteration = 0; iteration < 40; ++iteration) {
    std::array<std::array<double, 6>, 5> a{};
    for (int k = 0; k < n; ++k) {
      const double t = ref[std::size_t(k)];
      for (int j = 0; j < m; ++j) a[k][j] = std::pow(t, j);
      a[k][m] = (k % 2 ? -1.0 : 1.0) / weight(t);
      a[k][n] = target(t, h);
    }
    const std::array<double, 5> x = solve(a, n);
    std::copy(x.begin(), x.begin() + m, q.begin());
    level = std::abs(x[m]);
    // Alternating extrema of the error on a dense grid: one per run of equal sign.
    std::vector<double> at, value;
    for (int i = 1; i < kGrid - 1; ++i) {
      const double t = double(i) / (kGrid - 1);
      const double e = weight(t) * (target(t, h) - q_at(q, m, t));
      if (!value.empty() && (e > 0) == (value.back() > 0)) {
        if (std::abs(e) > std::abs(value.back())) { at.back() = t; value.back() = e; }
      } else {
        at.push_back(t);
        value.push_back(e);
      }
    }
    while (int(at.size()) > n) {
      const bool drop_front = std::abs(value.front()) < std::abs(value.back());
      at.erase(drop_front ? at.begin() : at.end() - 1);
      value.erase(drop_front ? value.begin() : value.end() - 1);
    }
    if (int(at.size()) < n) break;
    double worst = 0;
    for (double v : value) worst = std::max(worst, std::abs(v));
    ref = at;
    if (worst <= level * (1.0 + 1e-9)) break;
  }
  if (levelled_error) *levelled_error = level;
  return to_power_basis(q, degree);
}

Poly minimax_poly(int degree, double h) {
  struct Table {
    std::vector<Poly> at_node;
  };
  static std::unique_ptr<Table> tables[5];
  static std::once_flag once[5];
  std::call_once(once[degree], [degree] {
    tables[degree] = std::make_unique<Table>();
    const int nodes = int(std::log10(BoundTable::kMaxH) * BoundTable::kPerDecade) + 1;
    for (int k = 0; k < nodes; ++k) tables[degree]->at_node.push_back(remez_minimax(degree, interval_start(k)));
  });
  const std::vector<Poly>& node = tables[degree]->at_node;
  const double x = std::clamp(std::log10(std::max(h, 1.0)) * BoundTable::kPerDecade, 0.0, double(node.size() - 1));
  const int k = std::min(int(x), int(node.size()) - 2);
  const double f = x - k;
  Poly p;
  p.degree = degree;
  for (int j = 0; j <= degree; ++j) p.c[j] = (1.0 - f) * node[std::size_t(k)].c[j] + f * node[std::size_t(k + 1)].c[j];
  return p;
}

// minimax:D — for each span the tabulated near-best polynomial of degree D with exact ends,
// evaluated per pixel like the paper's polynomials (polynomial.h, span_polynomial_tw).
const PolynomialFamily& minimax_family(int degree) {
  static const PolynomialFamily families[3] = {
      {Kernel::Minimax2, [](double h) { return minimax_poly(2, h); }, {}},
      {Kernel::Minimax3, [](double h) { return minimax_poly(3, h); }, {}},
      {Kernel::Minimax4, [](double h) { return minimax_poly(4, h); }, {}}};
  return families[degree - 2];
}

const BoundTable& minimax_bounds(int degree) {
  static std::unique_ptr<BoundTable> tables[3];
  static std::once_flag once[3];
  std::call_once(once[degree - 2], [degree] { tables[degree - 2] = std::make_unique<BoundTable>(make_bound_table(minimax_family(degree))); });
  return *tables[degree - 2];
}

std::unique_ptr<TwModel> make_minimax_model(int degree) {
  return std::make_unique<PolynomialModel>("minimax:" + std::to_string(degree), minimax_family(degree), minimax_bounds(degree));
}

}  // namespace pcphong
