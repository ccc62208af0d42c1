// What the polynomial models share: evaluating a family p_h(t_v), reflecting it for h < 1, falling
// back to exact where its bound table marks h unusable, and a span's polynomial (polynomial.h).
#pragma once
#include <functional>

#include "cpu/models/error_bounds.h"
#include "cpu/models/polynomial.h"
#include "cpu/models/tw_model.h"

namespace pcphong {

struct PolynomialFamily {
  Kernel kernel = Kernel::Quadratic;
  std::function<Poly(double h)> first;   // on [0, 1/2], or on [0, 1] when `second` is empty
  std::function<Poly(double h)> second;  // on [1/2, 1] (piecewise)
};

// p_h(t) for h >= 1.
double evaluate(const PolynomialFamily& f, double tv, double h);

// The paper's three families (quadratic.cpp, piecewise.cpp, cubic.cpp); minimax.h has the others.
const PolynomialFamily& quadratic_family();
const PolynomialFamily& piecewise_family();
const PolynomialFamily& cubic_family();

// The family's bound table (built on first use by the caller and kept).
BoundTable make_bound_table(const PolynomialFamily& f);

// The span's polynomial: the family's for max(h, 1/h), reflected when h < 1. False where the
// table says the family cannot follow h (or the span has no length): then the model is exact.
bool span_polynomial(const PolynomialFamily& f, const BoundTable& table, const SpanParams& s, SpanPolynomial& out);

// Fills the span: exact where span_polynomial is false, else span_polynomial_tw per pixel.
FillResult fill_polynomial(const PolynomialFamily& f, const BoundTable& table, const SpanParams& s, float* tw);

// A TwModel over a polynomial family.
class PolynomialModel : public TwModel {
 public:
  PolynomialModel(std::string name, PolynomialFamily family, const BoundTable& table)
      : name_(std::move(name)), family_(std::move(family)), table_(table) {}
  std::string name() const override { return name_; }
  FillResult fill(const SpanParams& s, float* tw) const override { return fill_polynomial(family_, table_, s, tw); }
  InlineTw inline_tw() const override { return InlineTw::Polynomial; }
  bool span_polynomial(const SpanParams& s, SpanPolynomial& out, float* tw) const override {
    if (pcphong::span_polynomial(family_, table_, s, out)) return true;
    fill_exact_fallback(s, tw);
    return false;
  }
  const BoundTable& table() const { return table_; }

 private:
  std::string name_;
  PolynomialFamily family_;
  const BoundTable& table_;
};

}  // namespace pcphong
