// Perspective-correct values at the span ends and across spans, against the formula in double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "cpu/models/tw_model.h"
#include "cpu/raster.h"

namespace pcphong {
namespace {

// Paper eq. 4 in double.
double tw_exact(double tv, double za, double zb) { return za * tv / (zb - tv * (zb - za)); }

TEST(Exact, MatchesPaperEquation4) {
  const auto model = make_model("exact");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> z(0.1, 1000.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double za = z(rng), zb = z(rng);
    SpanParams s{0.5f, 1.0f / 64.0f, 64, float(1.0 / za), float(1.0 / zb), 0.0f};
    float tw[64];
    model->fill(s, tw);
    for (int i = 0; i < 64; ++i) ASSERT_NEAR(tw[i], tw_exact((0.5 + i) / 64.0, za, zb), 2e-6) << za << " " << zb;
  }
}

TEST(Exact, EndsAreExactAndEqualDepthsAreLinear) {
  const auto model = make_model("exact");
  float tw[3];
  model->fill(SpanParams{0.0f, 0.5f, 3, 0.25f, 0.0625f, 0.0f}, tw);
  EXPECT_EQ(tw[0], 0.0f);
  EXPECT_FLOAT_EQ(tw[2], 1.0f);
  model->fill(SpanParams{0.0f, 0.5f, 3, 0.5f, 0.5f, 0.0f}, tw);
  EXPECT_FLOAT_EQ(tw[1], 0.5f);
}

TEST(Affine, IsTheScreenParameter) {
  const auto model = make_model("affine");
  EXPECT_TRUE(model->screen_linear());
  float tw[4];
  model->fill(SpanParams{0.5f, 0.25f, 4, 1.0f, 0.01f, 0.0f}, tw);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(tw[i], (0.5f + i) * 0.25f);
}

TEST(Models, UnknownNameIsRejected) { EXPECT_THROW(make_model("cubicle"), UnknownModel); }

// The span ends on the edges: the value at the point where the row meets an edge equals the
// perspective-correct value along that edge, (1-s) a_p/w_p + s a_q/w_q over (1-s)/w_p + s/w_q,
// computed in double.
TEST(SpanEnds, EdgeValuesArePerspectiveCorrect) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(0.0f, 200.0f), w(0.2f, 20.0f), attr(-1.0f, 1.0f);
  const auto model = make_model("exact");
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SetupTriangle t;
    for (WindowVertex& v : t.v) {
      v.x = pos(rng);
      v.y = pos(rng);
      v.oow = 1.0f / w(rng);
      v.normal = glm::vec3(attr(rng), attr(rng), attr(rng));
    }
    const EdgeWalkT<float> walk = make_edge_walk(t);
    if (walk.degenerate) continue;
    const float yc = std::floor(0.5f * (walk.bottom->y + walk.top->y)) + 0.5f;
    SpanEnd a, b;
    span_ends(walk, yc, EdgeMode::Exact, *model, a, b);
    for (const SpanEnd* e : {&a, &b}) {
      // The edge this end lies on: the one whose line meets the row nearest to e->x.
      double best = 1e30, ref_n = 0, ref_oow = 0, scale = 0;
      for (int k = 0; k < 3; ++k) {
        const WindowVertex &p = t.v[k], &q = t.v[(k + 1) % 3];
        if (p.y == q.y) continue;
        const double s = (double(yc) - p.y) / (double(q.y) - p.y);
        if (s < 0 || s > 1) continue;
        const double x = p.x + s * (double(q.x) - p.x);
        if (std::abs(x - e->x) < best) {
          best = std::abs(x - e->x);
          ref_oow = (1 - s) * p.oow + s * q.oow;
          ref_n = ((1 - s) * p.oow * p.normal.x + s * q.oow * q.normal.x) / ref_oow;
          scale = double(p.oow) + q.oow;
        }
      }
      ASSERT_LT(best, 1e-3) << trial;
      // Float error of a few operations on values of magnitude 1 (normal) and `scale` (1/w).
      EXPECT_NEAR(e->normal.x, ref_n, 1e-5) << trial;
      EXPECT_NEAR(e->oow, ref_oow, 1e-6 * scale) << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 900);
}

// span_ends for float runs vector code (raster.cpp): it must equal the scalar specification bit
// for bit, every field of both ends, on every row of random triangles (rows beyond the triangle
// included, which extrapolate along the edges and may swap the ends), for exact and screen-linear
// edges. Compared as bytes: -0.0 against 0.0 or a NaN would show. So must span_ends_with_inputs,
// the ends and the material inputs' ends at once (the used inputs only: the others are not written).
TEST(SpanEnds, VectorCodeEqualsTheScalarCode) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(-20.0f, 220.0f), w(0.05f, 50.0f), attr(-3.0f, 3.0f);
  const auto model = make_model("exact");
  int rows = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SetupTriangle t;
    for (WindowVertex& v : t.v) {
      v.x = pos(rng);
      v.y = trial % 7 == 0 ? std::floor(pos(rng) / 8.0f) : pos(rng);  // some horizontal edges
      v.z = attr(rng);
      v.oow = 1.0f / w(rng);
      v.normal = glm::vec3(attr(rng), attr(rng), attr(rng));
      v.position = glm::vec3(attr(rng), attr(rng), attr(rng)) * 100.0f;
    }
    TriangleInputsT<float> inputs;
    for (InputVaryingsT<float>& at : inputs.at)
      for (float& v : at.v) v = attr(rng);
    const int used[3] = {0, kInputVaryings / 2, kInputVaryings - 1};
    const EdgeWalkT<float> walk = make_edge_walk(t);
    if (walk.degenerate) continue;
    for (EdgeMode mode : {EdgeMode::Exact, EdgeMode::ScreenLinear})
      for (float yc = std::floor(walk.bottom->y) - 1.5f; yc < walk.top->y + 2.0f; yc += 1.0f) {
        SpanEnd a, b, sa, sb, wa, wb;
        span_ends(walk, yc, mode, *model, a, b);
        span_ends_scalar(walk, yc, mode, *model, sa, sb);
        ASSERT_EQ(std::memcmp(&a, &sa, sizeof a), 0) << trial << " " << yc;
        ASSERT_EQ(std::memcmp(&b, &sb, sizeof b), 0) << trial << " " << yc;
        InputVaryingsT<float> ia, ib, wia, wib;
        input_span_ends(walk, t, inputs, yc, mode, *model, used, 3, ia, ib);
        span_ends_with_inputs(walk, t, inputs, yc, mode, used, 3, wa, wb, wia, wib);
        ASSERT_EQ(std::memcmp(&wa, &sa, sizeof a), 0) << trial << " " << yc;
        ASSERT_EQ(std::memcmp(&wb, &sb, sizeof b), 0) << trial << " " << yc;
        for (const int k : used) {
          ASSERT_EQ(std::memcmp(&wia.v[k], &ia.v[k], sizeof(float)), 0) << trial << " " << yc << " " << k;
          ASSERT_EQ(std::memcmp(&wib.v[k], &ib.v[k], sizeof(float)), 0) << trial << " " << yc << " " << k;
        }
        ++rows;
      }
  }
  EXPECT_GT(rows, 100000);
}

}  // namespace
}  // namespace pcphong

namespace pcphong {
namespace {

WindowVertex window_vertex(float x, float y, float z, float w, glm::vec3 normal) {
  WindowVertex v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.oow = 1.0f / w;
  v.normal = normal;
  v.position = normal * 2.0f;
  return v;
}

// llvmpipe's plane equations (setup.h, PlaneT) are planes through the vertices: evaluated at a
// vertex that sits on a pixel centre they give its depth, 1/w, and, divided by 1/w there, its
// varyings; in between, a/w over 1/w is perspective-correct (GL 4.6 core spec. eq. 14.9).
TEST(Planes, PassThroughTheVerticesAndArePerspectiveCorrect) {
  for (bool counter_clockwise : {true, false}) {
    const WindowVertex a = window_vertex(10.5f, 10.5f, 0.25f, 2.0f, {1, 0, 0});
    const WindowVertex b = window_vertex(50.5f, 12.5f, 0.5f, 8.0f, {0, 1, 0});
    const WindowVertex c = window_vertex(20.5f, 40.5f, 0.75f, 4.0f, {0, 0, 1});
    SetupTriangle t;
    ASSERT_TRUE(counter_clockwise ? setup_triangle(a, b, c, false, CullMode::None, t, VaryingPlanes::Perspective)
                                  : setup_triangle(a, c, b, false, CullMode::None, t, VaryingPlanes::Perspective));
    for (const WindowVertex* v : {&a, &b, &c}) {
      const int x = int(v->x), y = int(v->y);
      EXPECT_NEAR(t.z.at(x, y), v->z, 1e-6);
      EXPECT_NEAR(t.oow.at(x, y), v->oow, 1e-6);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.varying[k].at(x, y) / t.oow.at(x, y), v->normal[k], 1e-5);
    }
    // The midpoint of a -> b on screen is at t_w = oow_b / (oow_a + oow_b) = 0.2 of the way.
    const double s = 0.125 / (0.5 + 0.125);
    const int mx = 30, my = 11;  // (30.5, 11.5): halfway from a to b
    EXPECT_NEAR(t.varying[1].at(mx, my) / t.oow.at(mx, my), s, 1e-5);
    EXPECT_NEAR(t.z.at(mx, my), 0.375, 1e-6);  // depth is screen-linear
  }
}

}  // namespace
}  // namespace pcphong
