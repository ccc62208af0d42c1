// The comparison rules on tiny synthetic images, one rule per test; and the harness catches a
// renderer that is one pixel or 2 LSB off.
#include <gtest/gtest.h>

#include "cli/renderer_registry.h"
#include "compare/compare.h"
#include "core/renderer.h"
#include "scene/builtin_scenes.h"

namespace pcphong {
namespace {

Image flat(int w, int h, float v) {
  Image im(w, h);
  for (std::size_t i = 0; i < im.pixel_count(); ++i) {
    im.rgba[i] = glm::vec4(v, v, v, 1.0f);
    im.covered[i] = 1;
  }
  return im;
}

TEST(Compare, IdenticalImagesPass) {
  const Image a = flat(100, 100, 0.5f);
  const CompareResult r = compare_images(a, a, {});
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.identical, 10000u);
  EXPECT_EQ(r.max_error, 0.0);
}

TEST(Compare, OneLsbOnAFewPixelsPassesAndOnManyWarns) {
  const Image a = flat(100, 100, 0.4f);  // 102 LSB; +1/255 gives 103
  Image b = a;
  for (int i = 0; i < 5; ++i) b.rgba[std::size_t(i)] += glm::vec4(1.0f / 255.0f, 0, 0, 0);
  EXPECT_EQ(compare_images(a, b, {}).verdict, Verdict::Pass);  // 0.05 % not identical <= 0.1 %
  for (int i = 0; i < 50; ++i) b.rgba[std::size_t(i)] = a.rgba[0] + glm::vec4(1.0f / 255.0f, 0, 0, 0);
  EXPECT_EQ(compare_images(a, b, {}).verdict, Verdict::Warning);  // 0.5 %
}

TEST(Compare, TwoLsbOffEverywhereFails) {
  const Image a = flat(64, 64, 0.5f);
  Image b = a;
  for (glm::vec4& p : b.rgba) p.g += 2.0f / 255.0f;
  const CompareResult r = compare_images(a, b, {});
  EXPECT_EQ(r.verdict, Verdict::Failure);
  EXPECT_EQ(r.max_error, 2.0);
  EXPECT_EQ(r.worst_channel, 1);
}

TEST(Compare, CoverageMismatchFails) {
  const Image a = flat(100, 100, 0.5f);
  Image b = a;
  b.covered[0] = b.covered[1] = 0;  // 0.02 % > 0.01 %
  const CompareResult r = compare_images(a, b, {});
  EXPECT_EQ(r.coverage_mismatches, 2u);
  EXPECT_EQ(r.verdict, Verdict::Failure);
}

// A difference of the same triangle is "another texel or weight" when it is more than 1 LSB beyond
// the lighting's part of the pixel's bound and its texture part accounts for the rest.
TEST(Compare, ADifferenceOnlyTheTextureTermExplainsIsClassedTexel) {
  const Image a = flat(4, 1, 0.4f);  // 102 LSB
  Image b = a;
  b.primitive.assign(4, PrimitiveId{7, 0});
  Image ref = a;
  ref.primitive = b.primitive;
  b.error_bound_lsb = {6.0f, 6.0f, 6.0f, 6.0f};
  b.texture_bound_lsb = {5.5f, 0.0f, 5.5f, 2.0f};  // lighting parts 0.5, 6, 0.5, 4
  const float lsb = 1.0f / 255.0f;
  b.rgba[0].r += 3 * lsb;  // beyond 1 + floor(0.5): the texture's
  b.rgba[1].r += 3 * lsb;  // no texture part: shading
  b.rgba[2].r += 1 * lsb;  // within 1 LSB: rounding, shading
  b.rgba[3].r += 3 * lsb;  // within 1 + floor(4): the lighting's bound explains it
  const CompareResult r = compare_images(ref, b, {}, &b.error_bound_lsb);
  EXPECT_EQ(r.differ_texel, 1u);
  EXPECT_EQ(r.differ_shading, 3u);
  EXPECT_EQ(classify_pixel(ref, b, 0, 3), PixelClass::Texel);
  EXPECT_STREQ(pixel_class_name(PixelClass::Texel), "another texel or weight");
}

TEST(Compare, HardfailCatchesASinglePixel) {
  const Image a = flat(100, 100, 0.5f);
  Image b = a;
  b.rgba[77].r = 1.0f;
  CompareThresholds t;
  t.fail = 255;  // the per-pixel fail rule alone would pass
  t.warnpercent = 100;
  EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::Pass);
  t.hardfail = 100;
  EXPECT_EQ(compare_images(a, b, t).verdict, Verdict::Failure);
}

TEST(Compare, SizeMismatchThrows) {
  EXPECT_THROW(compare_images(flat(4, 4, 0), flat(4, 5, 0), {}), SizeMismatch);
}

// A renderer shifted by one pixel, or off by 2 LSB, must fail against the honest one.
TEST(Discrimination, OnePixelShiftAndTwoLsbAreCaught) {
  const Scene scene = find_builtin_scene("spheres")->make();
  const View view = make_view(scene, 0, {320, 240});
  const Image honest = make_renderer("cpu")->render(scene, view, {});
  Image shifted(honest.width, honest.height), brighter = honest;
  for (int y = 0; y < honest.height; ++y)
    for (int x = 1; x < honest.width; ++x) {
      shifted.rgba[shifted.index(x, y)] = honest.rgba[honest.index(x - 1, y)];
      shifted.covered[shifted.index(x, y)] = honest.covered[honest.index(x - 1, y)];
    }
  for (glm::vec4& p : brighter.rgba) p += glm::vec4(2.0f / 255.0f, 0, 0, 0);
  EXPECT_EQ(compare_images(honest, shifted, {}).verdict, Verdict::Failure);
  EXPECT_EQ(compare_images(honest, brighter, {}).verdict, Verdict::Failure);
}

}  // namespace
}  // namespace pcphong
