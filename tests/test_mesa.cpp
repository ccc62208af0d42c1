// The Mesa reference itself: backends agree bit for bit, drivers within their measured
// difference, and bad requests fail before a context is made.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli/renderer_registry.h"
#include "compare/compare.h"
#include "core/renderer.h"
#include "scene/builtin_scenes.h"
#include "test_scenes.h"

namespace pcphong {
namespace {

Image mesa(const Scene& scene, const std::string& backend, const std::string& driver, Interp interp = Interp::Smooth) {
  RenderOptions o;
  o.backend = backend;
  o.driver = driver;
  o.interp = interp;
  const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, {320, 240});
  return make_renderer("mesa")->render(scene, view, o);
}

bool bit_identical(const Image& a, const Image& b) {
  if (a.pixel_count() != b.pixel_count()) return false;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    if (a.rgba[i] != b.rgba[i] || a.covered[i] != b.covered[i]) return false;
  return true;
}

TEST(Mesa, EglAndOsmesaRendersAreIdentical) {
#if !PCPHONG_HAVE_OSMESA
  // Built without OSMesa (Mesa 25.1 and later have none): asking for it is one clear error.
  const Scene spheres = find_builtin_scene("spheres")->make();
  EXPECT_THROW(mesa(spheres, "osmesa", "llvmpipe"), RenderError);
  GTEST_SKIP() << "built without OSMesa: only the EGL backend is tested";
#endif
  for (const char* name : {"spheres", "nearplane", "horizon"}) {
    const Scene s = find_builtin_scene(name)->make();
    const Image egl = mesa(s, "egl", "llvmpipe"), osmesa = mesa(s, "osmesa", "llvmpipe");
    EXPECT_TRUE(bit_identical(egl, osmesa)) << name;
    EXPECT_NE(egl.metadata.at("gl_renderer").find("llvmpipe"), std::string::npos);
  }
}

// An RGBA8 target (bench's llvmpipe configuration, RenderOptions::colour8) holds what GL's float to
// UNORM8 conversion (to_rgba8) makes of the RGBA32F render: the CPU's 8-bit path mirrors it.
TEST(Mesa, Rgba8TargetHoldsTheConvertedFloatColours) {
  for (const char* name : {"spheres", "grazing", "corridor"}) {
    const Scene s = find_builtin_scene(name)->make();
    const View view = make_view(s, kDefaultCamera, {320, 240});
    RenderOptions o;
    const Image f = make_renderer("mesa")->render(s, view, o);
    o.colour8 = true;
    const Image eight = make_renderer("mesa")->render(s, view, o);
    ASSERT_EQ(eight.format, ColourFormat::Unorm8);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < f.pixel_count(); ++i) differ += !(to_rgba8(f.rgba[i]) == eight.rgba8[i]);
    EXPECT_EQ(differ, 0u) << name;
    EXPECT_EQ(f.covered, eight.covered) << name;
  }
}

TEST(Mesa, EveryOutputNamesTheRendererAndMesaVersion) {
  const Image im = mesa(find_builtin_scene("grazing")->make(), "egl", "llvmpipe");
  EXPECT_FALSE(im.metadata.at("gl_version").empty());
  EXPECT_NE(im.metadata.at("mesa_version"), "unknown");
}

// softpipe and llvmpipe are two implementations of the same GL: they differ where their
// rasterization rules differ (softpipe's tie rule, MESA.md) and in float rounding. Measured on the
// four single-sided built-in scenes at 320x240 (2026-12-13, Mesa 22.3.6, this machine):
//   spheres   0.0081 % coverage mismatch, 0 % > 1 LSB,      max 1 LSB, 99.968 % identical
//   corridor  0 %,                        0 % > 1 LSB,      max 1 LSB, 99.997 % identical
//   horizon   0 %,                        0.0922 % > 1 LSB, max 2 LSB, 99.688 % identical
//   tiny      0 %,                        0 % > 1 LSB,      max 1 LSB, 99.995 % identical
// The bound is the worst of these with a factor of about 2 for the host's instruction set
// (MESA.md: AVX2 vs SSE4.1 moved 16 sphere pixels by 1 LSB): 0.02 % coverage, 0.2 % over
// 1 LSB, no pixel over 2 LSB, 99.4 % identical.
//
// Single-sided scenes only: with a double-sided material softpipe's gl_FrontFacing is inverted
// relative to its own culling in these FBO renders (grazing, nearplane: 89-99 % of pixels lit
// from the wrong side; the same scene made single-sided draws identically to llvmpipe), so
// double-sided lighting is checked against llvmpipe alone. docs/findings.md.
TEST(Mesa, SoftpipeAndLlvmpipeAgreeWithinTheirMeasuredDifference) {
  for (const char* name : {"spheres", "corridor", "horizon", "tiny"}) {
    const Scene s = find_builtin_scene(name)->make();
    const Image lp = mesa(s, "egl", "llvmpipe"), sp = mesa(s, "egl", "softpipe");
    EXPECT_NE(sp.metadata.at("gl_renderer").find("softpipe"), std::string::npos);
    const CompareResult r = compare_images(lp, sp, {});
    std::printf("softpipe vs llvmpipe, %s: %zu covered, %.4f %% coverage mismatch, %.4f %% > 1 LSB, max %.0f LSB, "
                "%.3f %% identical\n", name, r.covered, r.percent(r.coverage_mismatches), r.percent(r.over_fail),
                r.max_error, r.percent(r.identical));
    EXPECT_LE(r.percent(r.coverage_mismatches), 0.02) << name;
    EXPECT_LE(r.percent(r.over_fail), 0.2) << name;
    EXPECT_LE(r.max_error, 2.0) << name;
    EXPECT_GE(r.percent(r.identical), 99.4) << name;
    EXPECT_GT(r.covered, 1000u);
  }
}

TEST(Mesa, UnknownDriverOrBackendIsAClearError) {
  const Scene s = find_builtin_scene("grazing")->make();
  try {
    mesa(s, "egl", "swrast");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("swrast"), std::string::npos);
  }
  EXPECT_THROW(mesa(s, "glx", "llvmpipe"), RenderError);
}

}  // namespace
// Beyond a span's ends every model but affine takes eq. 4 (models/polynomial.h,
// beyond_span_ends), so on slivers, where such pixels are many and the approximations' own error
// is small, every approximation is as close to Mesa as exact is. Clamped to [0, 1] there, as they
// were, newton, cubic and the rest were 6 LSB off where exact was within 2 (the same scene made
// in Python, 640x480).
TEST(MesaSlivers, ApproximationsAreExactBeyondTheSpanEnds) {
  const Scene scene = sliver_scene();
  const View view = make_view(scene, 0, {640, 480});
  RenderOptions o;
  const Image reference = make_renderer("mesa")->render(scene, view, o);
  const auto cpu = make_renderer("cpu");
  o.model = "exact";
  const CompareResult exact = compare_images(reference, cpu->render(scene, view, o), {});
  EXPECT_GT(exact.covered, 20000u);
  EXPECT_LE(exact.max_error, 2.0);
  for (const char* model : {"newton", "quadratic", "piecewise", "cubic", "minimax:3", "adaptive:0.5"}) {
    o.model = model;
    const CompareResult r = compare_images(reference, cpu->render(scene, view, o), {});
    EXPECT_LE(r.max_error, exact.max_error) << model << " at (" << r.worst_x << ", " << r.worst_y << ")";
  }
}

}  // namespace pcphong
