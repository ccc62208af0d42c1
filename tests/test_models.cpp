// The t_w models as pure functions: the paper's polynomials and their errata, the bounds every
// model reports, the range of t_w, and the minimax construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cpu/models/error_bounds.h"
#include "cpu/models/minimax.h"
#include "cpu/models/paper_polynomials.h"
#include "cpu/models/polynomial.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

const double kHs[] = {1.25, 1.5, 2.0, 3.0, 4.0, 5.0, 10.0};

TEST(PaperPolynomials, QuadraticMatchesExactAtItsNodes) {
  for (double h : kHs)
    for (double t : {0.0, 0.5, 1.0}) EXPECT_NEAR(paper_quadratic(h)(t), exact_tw(t, h), 1e-12) << h << " " << t;
}

TEST(PaperPolynomials, PiecewiseMatchesExactAtItsNodes) {
  for (double h : kHs) {
    for (double t : {0.0, 0.25, 0.5}) EXPECT_NEAR(paper_piecewise_first(h)(t), exact_tw(t, h), 1e-12) << h << " " << t;
    for (double t : {0.5, 0.75, 1.0}) EXPECT_NEAR(paper_piecewise_second(h)(t), exact_tw(t, h), 1e-12) << h << " " << t;
  }
}

TEST(PaperPolynomials, CubicMatchesExactAtItsNodes) {
  for (double h : kHs)
    for (double t : {0.0, 1.0 / 3, 2.0 / 3, 1.0}) EXPECT_NEAR(paper_cubic(h)(t), exact_tw(t, h), 1e-12) << h << " " << t;
}

TEST(PaperErrata, PrintedEquation5IsNotOneAtTheFarEnd) {
  for (double h : kHs) {
    EXPECT_NEAR(printed_eq5(1.0, h), 1.0 / (2 * h - 1), 1e-12);
    EXPECT_GT(std::abs(printed_eq5(1.0, h) - 1.0), 1e-3) << h;
  }
}

TEST(PaperErrata, PrintedPiecewiseFirstHalfMissesItsNodes) {
  for (double h : kHs) EXPECT_GT(std::abs(printed_piecewise_first(h)(0.5) - exact_tw(0.5, h)), 1e-3) << h;
}

TEST(PaperErrata, PrintedPiecewiseSecondHalfDoesNotReachOne) {
  for (double h : kHs) {
    const Poly p = printed_piecewise_second(h);
    EXPECT_GT(std::abs(p.c[0] + p.c[1] + p.c[2] - 1.0), 1e-3) << h;  // a + b + c != 1
  }
}

// A span's polynomial per pixel (polynomial.h) is the polynomial at t_i, to double rounding, and
// reflected it is 1 - p(1 - t_i).
TEST(SpanPolynomial, MatchesDirectEvaluationOverLongSpans) {
  const Poly p = paper_cubic(7.0);
  SpanPolynomial s;
  s.degree = p.degree;
  for (int k = 0; k <= p.degree; ++k) s.c[0][k] = s.c[1][k] = p.c[k];
  s.split = 2000;
  s.t0 = 0.0005;
  s.dt = 1.0 / 2000;
  for (bool reflect : {false, true}) {
    s.reflect = reflect;
    for (int i = 0; i < 2000; ++i) {
      const double t = 0.0005 + i / 2000.0;
      const double want = reflect ? 1.0 - p(1.0 - t) : p(t);
      EXPECT_NEAR(span_polynomial_tw(s, i), std::clamp(want, 0.0, 1.0), 1e-7) << i << " " << reflect;
    }
  }
}

TEST(Minimax, EquioscillatesAndBeatsThePaperAtTheSameDegree) {
  for (double h : {1.5, 2.0, 3.0}) {
    for (int degree : {2, 3}) {
      double level = 0;
      const Poly p = remez_minimax(degree, h, &level);
      double worst = 0, paper = 0;
      const Poly q = degree == 2 ? paper_quadratic(h) : paper_cubic(h);
      for (int i = 0; i <= 20000; ++i) {
        const double t = i / 20000.0;
        worst = std::max(worst, std::abs(p(t) - exact_tw(t, h)));
        paper = std::max(paper, std::abs(q(t) - exact_tw(t, h)));
      }
      EXPECT_NEAR(worst, level, 1e-3 * level) << h << " " << degree;  // the levelled error is the maximum
      EXPECT_LT(worst, paper) << h << " " << degree;
      EXPECT_NEAR(p(0.0), 0.0, 1e-15);
      EXPECT_NEAR(p(1.0), 1.0, 1e-12);
    }
  }
}

TEST(BoundTable, HoldsAgainstSixteenTimesDenserSampling) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> lg(0.0, 1.5);
  for (const char* name : {"quadratic", "piecewise", "cubic", "minimax:2", "minimax:3", "minimax:4"}) {
    const auto model = make_model(name);
    for (int trial = 0; trial < 40; ++trial) {
      const double h = std::pow(10.0, lg(rng));
      SpanParams s{0.0f, 1.0f / 32768.0f, 32769, 1.0f, float(1.0 / h), 0.0f};
      std::vector<float> tw(32769);
      const FillResult r = model->fill(s, tw.data());
      double worst = 0;
      for (int i = 0; i < 32769; ++i) worst = std::max(worst, std::abs(tw[std::size_t(i)] - exact_tw(i / 32768.0, span_h(s))));
      EXPECT_LE(worst, r.tw_error_bound) << name << " h=" << h << " kernel " << kernel_name(r.kernel);
    }
  }
}

// Random spans of every kind: any h from 1e-6 to 1e6, lengths from a pixel to 4000, pixel
// centres a little beyond the ends as after snapping.
// Within the span's ends every approximation stays in [0, 1] and within its bound of eq. 4; beyond
// them (pixel centres coverage reaches past the ends) it is eq. 4 itself, bit for bit.
TEST(Models, EveryModelStaysInRangeAndWithinItsBound) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> lg(-6.0, 6.0), len(0.0, 3.6), off(-0.004, 0.5);
  for (const std::string& name : model_names()) {
    if (name == "affine" || name == "exact" || name == "plane") continue;  // they extrapolate like GL's planes
    const auto model = make_model(name);
    for (int trial = 0; trial < 3000; ++trial) {
      const double h = std::pow(10.0, lg(rng)), length = std::pow(10.0, len(rng));
      SpanParams s;
      s.oow_a = 1.0f;
      s.oow_b = float(1.0 / h);
      s.inv_length = float(1.0 / length);
      s.offset0 = float(off(rng));
      s.count = std::max(1, int(std::floor(length - s.offset0)) + 1);
      std::vector<float> tw(std::size_t(s.count));
      const FillResult r = model->fill(s, tw.data());
      for (int i = 0; i < s.count; ++i) {
        const float t = span_tv(s, i);
        if (beyond_span_ends(t)) {  // eq. 4 extrapolated, as exact and GL's planes (polynomial.h)
          ASSERT_EQ(tw[std::size_t(i)], exact_tw(t, s.oow_a, s.oow_b)) << name << " i=" << i << " t_v=" << t;
          continue;
        }
        ASSERT_GE(tw[std::size_t(i)], 0.0f) << name;
        ASSERT_LE(tw[std::size_t(i)], 1.0f) << name;
        ASSERT_LE(std::abs(tw[std::size_t(i)] - exact_tw(t, span_h(s))), r.tw_error_bound)
            << name << " h=" << h << " length=" << length << " i=" << i << " kernel " << kernel_name(r.kernel);
      }
    }
  }
}

TEST(Models, FarEndOnTheLeftMirrorsTheFarEndOnTheRight) {
  for (const char* name : {"quadratic", "piecewise", "cubic", "minimax:3"}) {
    const auto model = make_model(name);
    const int n = 101;
    std::vector<float> right(n), left(n);
    model->fill(SpanParams{0.0f, 0.01f, n, 1.0f, 0.4f, 0.0f}, right.data());  // h = 2.5
    model->fill(SpanParams{0.0f, 0.01f, n, 0.4f, 1.0f, 0.0f}, left.data());   // h = 0.4
    for (int i = 0; i < n; ++i) EXPECT_NEAR(left[std::size_t(i)], 1.0f - right[std::size_t(n - 1 - i)], 2e-6f) << name << " " << i;
  }
}

TEST(Models, PolynomialsFallBackToExactWhereTheyCannotFollowH) {
  float tw[8];
  EXPECT_EQ(make_model("quadratic")->fill(SpanParams{0.5f, 0.125f, 8, 1.0f, 0.2f, 0.0f}, tw).kernel, Kernel::Exact);  // h = 5
  EXPECT_EQ(make_model("quadratic")->fill(SpanParams{0.5f, 0.125f, 8, 1.0f, 0.5f, 0.0f}, tw).kernel, Kernel::Quadratic);
  EXPECT_EQ(make_model("cubic")->fill(SpanParams{0.5f, 0.125f, 8, 1.0f, 1e-3f, 0.0f}, tw).kernel, Kernel::Exact);
}

TEST(Models, ParametersAreParsedAndChecked) {
  EXPECT_EQ(make_model("subdiv:16")->name(), "subdiv:16");
  EXPECT_EQ(make_model("minimax:2")->name(), "minimax:2");
  EXPECT_EQ(make_model("adaptive")->name(), "adaptive:0.5");
  EXPECT_EQ(make_model("adaptive:2")->name(), "adaptive:2");
  EXPECT_THROW(make_model("subdiv:1"), UnknownModel);
  EXPECT_THROW(make_model("minimax:7"), UnknownModel);
  EXPECT_THROW(make_model("adaptive:x"), UnknownModel);
  EXPECT_THROW(make_model("exact:3"), UnknownModel);
}

}  // namespace
}  // namespace pcphong
