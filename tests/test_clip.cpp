// Homogeneous clipping: vertices outside one, two, three planes; behind the eye; NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cpu/clip.h"

namespace pcphong {
namespace {

ClipVertex cv(float x, float y, float z, float w, float attr = 0.0f) {
  ClipVertex v;
  v.clip = glm::vec4(x, y, z, w);
  v.normal = glm::vec3(attr);
  v.position = glm::vec3(attr);
  return v;
}

bool inside(const glm::vec4& p, float eps = 1e-5f) {
  return p.x <= p.w * (1 + eps) + eps && p.x >= -p.w * (1 + eps) - eps && p.y <= p.w * (1 + eps) + eps &&
         p.y >= -p.w * (1 + eps) - eps && p.z >= -p.w * (1 + eps) - eps && p.z <= p.w * (1 + eps) + eps;
}

TEST(Clip, TriangleInsideIsUntouched) {
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0, 1), cv(0.5f, 0, 0, 1), cv(0, 0.5f, 0, 1), ClipAttributes::Smooth, p));
  EXPECT_EQ(p.count, 3);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(p.v[i].made_by_clipper);
}

TEST(Clip, OneVertexOutsideGivesAQuad) {
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0, 1), cv(2, 0, 0, 1), cv(0, 0.5f, 0, 1), ClipAttributes::Smooth, p));
  EXPECT_EQ(p.count, 4);
  for (int i = 0; i < p.count; ++i) EXPECT_TRUE(inside(p.v[i].clip)) << i;
}

TEST(Clip, TwoVerticesOutsideGivesATriangle) {
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0, 1), cv(2, 0, 0, 1), cv(2, 0.5f, 0, 1), ClipAttributes::Smooth, p));
  EXPECT_EQ(p.count, 3);
  for (int i = 0; i < p.count; ++i) EXPECT_TRUE(inside(p.v[i].clip)) << i;
}

TEST(Clip, ThreeVerticesOutsideDifferentPlanesKeepsTheMiddle) {
  // Each vertex outside a different plane; the triangle still covers the centre of the view.
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(-3, -3, 0, 1), cv(3, -3, 0, 1), cv(0, 3, 0, 1), ClipAttributes::Smooth, p));
  EXPECT_GE(p.count, 5);
  for (int i = 0; i < p.count; ++i) EXPECT_TRUE(inside(p.v[i].clip)) << i;
}

TEST(Clip, AllOutsideOnePlaneIsDropped) {
  ClipPolygon p;
  EXPECT_FALSE(clip_triangle(cv(2, 0, 0, 1), cv(3, 0, 0, 1), cv(2, 1, 0, 1), ClipAttributes::Smooth, p));
}

TEST(Clip, VertexBehindTheEyeIsCutAtTheNearPlane) {
  // w < 0: behind the eye. The near plane z = -w keeps only the part in front.
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0.5f, 1), cv(0.2f, 0, -2.0f, -1.0f), cv(0, 0.2f, 0.5f, 1), ClipAttributes::Smooth, p));
  for (int i = 0; i < p.count; ++i) {
    EXPECT_GT(p.v[i].clip.w, 0.0f);
    EXPECT_GE(p.v[i].clip.z + p.v[i].clip.w, -1e-6f);
  }
}

TEST(Clip, SmoothAttributesAreLinearInClipSpace) {
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0, 1, 0.0f), cv(3, 0, 0, 1, 3.0f), cv(0, 0.5f, 0, 1, 0.0f), ClipAttributes::Smooth, p));
  for (int i = 0; i < p.count; ++i) {
    if (p.v[i].made_by_clipper && p.v[i].clip.y == 0.0f) {
      EXPECT_NEAR(p.v[i].normal.x, p.v[i].clip.x, 1e-6f);
    }
  }
}

TEST(Clip, NoPerspectiveAttributesAreRederivedInScreenSpace) {
  // Edge from (0,0,w=1) to (4,0,w=4): screen x goes 0 -> 1. The clipper's vertex on x = w is at
  // clip t = 1/... but at screen t = 1 along this edge's screen image. The attribute follows t_np.
  ClipPolygon p;
  ASSERT_TRUE(clip_triangle(cv(0, 0, 0, 1, 0.0f), cv(6, 0, 0, 4, 1.0f), cv(0, 0.5f, 0, 1, 0.0f), ClipAttributes::NoPerspective, p));
  bool found = false;
  for (int i = 0; i < p.count; ++i) {
    const ClipVertex& v = p.v[i];
    if (!v.made_by_clipper || v.clip.y != 0.0f) continue;
    found = true;
    const float screen = v.clip.x / v.clip.w;      // 1 on the plane
    EXPECT_NEAR(v.normal.x, screen / 1.5f, 1e-5f);  // the edge's screen x runs 0 -> 6/4
  }
  EXPECT_TRUE(found);
}

TEST(Clip, NaNOrInfDiscardsTheTriangle) {
  ClipPolygon p;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(clip_triangle(cv(nan, 0, 0, 1), cv(0.5f, 0, 0, 1), cv(0, 0.5f, 0, 1), ClipAttributes::Smooth, p));
  EXPECT_FALSE(clip_triangle(cv(0, 0, 0, inf), cv(0.5f, 0, 0, 1), cv(0, 0.5f, 0, 1), ClipAttributes::Smooth, p));
}

TEST(Clip, OutcodeBitsFollowThePlaneOrder) {
  EXPECT_EQ(outcode(glm::vec4(2, 0, 0, 1)), 1u);      // x > w
  EXPECT_EQ(outcode(glm::vec4(-2, 0, 0, 1)), 2u);     // x < -w
  EXPECT_EQ(outcode(glm::vec4(0, 2, 0, 1)), 4u);
  EXPECT_EQ(outcode(glm::vec4(0, -2, 0, 1)), 8u);
  EXPECT_EQ(outcode(glm::vec4(0, 0, -2, 1)), 16u);    // near
  EXPECT_EQ(outcode(glm::vec4(0, 0, 2, 1)), 32u);     // far
}

}  // namespace
}  // namespace pcphong
