// adaptive:TOL's plan of a span (cpu/shading_plan.h): the points a set of decisions asks for, in
// order and from where, the windows lit at every pixel, the extras' t_w and the bound; and the
// depth coverage that keeps hidden windows out of the decisions.
#include <gtest/gtest.h>

#include <vector>

#include "cpu/shading_plan.h"

namespace pcphong {
namespace {

TEST(SpanCoverage, FindsAPassingPixelInAnyRangeAcrossWords) {
  SpanCoverage c;
  c.reset(200);
  c.set(63);
  c.set(130);
  EXPECT_TRUE(c.any(63, 64));
  EXPECT_FALSE(c.any(0, 63));
  EXPECT_FALSE(c.any(64, 130));
  EXPECT_TRUE(c.any(64, 131));
  EXPECT_TRUE(c.any(0, 200));
  EXPECT_FALSE(c.any(131, 200));
  // A window interpolates the pixels between its points: its ends do not count.
  EXPECT_FALSE(c.shows(63, 96));
  EXPECT_TRUE(c.shows(62, 64));
  EXPECT_FALSE(c.shows(128, 130));
}

TEST(ShadingPlan, TopWindowsWholeHalvedAndRefinedGiveThePointsInOrder) {
  // 100 pixels: top windows [0, 32], [32, 64], [64, 96] and the short [96, 99].
  const int count = 100;
  const WindowPlan top[] = {{kTop, 0.1f}, {kTop / 2, 0.2f}, {0, 0.0f}, {0, 0.0f}};
  RefinedPoints r;
  refined_points(count, top, r);
  // The refined windows' points first (each with both ends), then the halved window's inner one.
  EXPECT_EQ(r.pixel, (std::vector<int>{64, 72, 80, 88, 96, 96, 99, 48}));
  EXPECT_EQ(r.first, (std::vector<int>{-1, 7, 0, 5}));
  EXPECT_EQ(r.refined, 7);
  EXPECT_EQ(r.count, 8);
  // The refined windows' decisions, one per pair of points side by side (pair 4 joins two windows).
  const WindowPlan sub[] = {{kWindow, 0.3f}, {4, 0.4f}, {0, 0.0f}, {2, 0.5f}, {-7, 99.0f}, {kWindow, 0.05f}};
  ShadingPlan plan;
  plan_shading(count, top, r, sub, [](int i) { return float(i) / 99.0f; }, plan);
  const std::vector<int> pixels{0, 32, 48, 64, 72, 76, 80, 88, 90, 92, 94, 96, 99};
  ASSERT_EQ(plan.points, int(pixels.size()));
  EXPECT_EQ(std::vector<int>(plan.pixel.begin(), plan.pixel.begin() + plan.points), pixels);
  const std::vector<int> from{point_source(PointFrom::Top, 0),     point_source(PointFrom::Top, 1),
                              point_source(PointFrom::Refined, 7), point_source(PointFrom::Top, 2),
                              point_source(PointFrom::Refined, 1), point_source(PointFrom::Extra, 0),
                              point_source(PointFrom::Refined, 2), point_source(PointFrom::Refined, 3),
                              point_source(PointFrom::Extra, 1),   point_source(PointFrom::Extra, 2),
                              point_source(PointFrom::Extra, 3),   point_source(PointFrom::Top, 3),
                              point_source(PointFrom::Top, 4)};
  EXPECT_EQ(std::vector<int>(plan.from.begin(), plan.from.begin() + plan.points), from);
  ASSERT_EQ(plan.extras, 4);
  EXPECT_EQ(std::vector<int>(plan.extra.begin(), plan.extra.begin() + 4), (std::vector<int>{76, 90, 92, 94}));
  EXPECT_FLOAT_EQ(plan.extra_tw[0], 76.0f / 99.0f);
  EXPECT_EQ(plan.lit_from, std::vector<int>{80});  // the window lit at every pixel
  EXPECT_EQ(plan.lit_to, std::vector<int>{88});
  EXPECT_FLOAT_EQ(plan.bound_lsb, 0.5f);  // the largest of the interpolated windows'
}

TEST(ShadingPlan, EveryTopWindowWholeIsTheTopPointsAlone) {
  const int count = 70;  // [0, 32], [32, 64], [64, 69]
  const WindowPlan top[] = {{kTop, 0.25f}, {kTop, 0.5f}, {kTop, 0.125f}};
  RefinedPoints r;
  refined_points(count, top, r);
  EXPECT_EQ(r.count, 0);
  ShadingPlan plan;
  plan_shading(count, top, r, nullptr, [](int) { return 0.0f; }, plan);
  EXPECT_EQ(std::vector<int>(plan.pixel.begin(), plan.pixel.begin() + plan.points), (std::vector<int>{0, 32, 64, 69}));
  EXPECT_EQ(plan.extras, 0);
  EXPECT_TRUE(plan.lit_from.empty());
  EXPECT_FLOAT_EQ(plan.bound_lsb, 0.5f);
}

}  // namespace
}  // namespace pcphong
