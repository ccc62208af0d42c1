// The colour bounds hold: on every built-in scene, each model's float colour differs from the
// exact model's by no more than the analytic bound the renderer recorded for that pixel
// (cpu/sensitivity.h times the model's t_w bound, plus the chord bound of rate:N's and adaptive's
// interpolated shading). For adaptive that bound is TOL, except where it took the exact division.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cli/renderer_registry.h"
#include "core/renderer.h"
#include "cpu/cpu_renderer.h"
#include "cpu/models/tw_model.h"
#include "scene/builtin_scenes.h"
#include "test_scenes.h"

namespace pcphong {
namespace {

TEST(ColourBounds, EveryModelStaysWithinItsRecordedBoundOnEveryBuiltinScene) {
  auto cpu = make_renderer("cpu");
  for (const BuiltinScene& b : every_scene_test_scenes()) {
    const Scene scene = b.make();
    const View view = make_view(scene, 0, {320, 240});
    RenderOptions exact_options;
    const Image exact = cpu->render(scene, view, exact_options);
    for (const std::string& model : model_names()) {
      // affine's edges differ; exact is the reference; plane is the other exact formulation
      // (llvmpipe's), which differs from exact by float rounding only and equals Mesa (test_mesa.cpp).
      if (model == "affine" || model == "exact" || model == "plane") continue;
      // gouraud records its t_w's bound, which does not cover its shading (its lighting's
      // deviation from an interpolated colour is not bounded: docs/design.md); the trade judges
      // it by its measured error (TradeRow::bound_covers_shading). rate:N and adaptive record
      // their chord bounds (docs/shading-bound.md) and are held to them here.
      if (!make_model(model)->bound_covers_shading()) continue;
      RenderOptions o;
      o.model = model;
      o.record_bounds = true;
      const Image im = cpu->render(scene, view, o);
      std::size_t violations = 0, covered = 0;
      double worst_excess = 0;
      for (std::size_t i = 0; i < im.pixel_count(); ++i) {
        if (!im.covered[i] || !exact.covered[i] || im.depth[i] != exact.depth[i]) continue;
        ++covered;
        for (int c = 0; c < 3; ++c) {
          const double a = std::clamp(im.rgba[i][c], 0.0f, 1.0f), e = std::clamp(exact.rgba[i][c], 0.0f, 1.0f);
          const double diff = 255.0 * std::abs(a - e);
          if (diff > im.error_bound_lsb[i] + 1e-3) {
            ++violations;
            worst_excess = std::max(worst_excess, diff - im.error_bound_lsb[i]);
          }
        }
      }
      EXPECT_EQ(violations, 0u) << b.name << " " << model << ": worst excess " << worst_excess << " LSB over "
                                << covered << " pixels";
      if (model.rfind("adaptive", 0) == 0) {
        std::size_t over_tol = 0;
        for (std::size_t i = 0; i < im.pixel_count(); ++i) over_tol += im.covered[i] && im.error_bound_lsb[i] > 0.5f;
        // Where even the exact division's float bound exceeds TOL the span took exact; report how often.
        std::printf("%s adaptive: %zu of %zu pixels with a bound above TOL (exact spans)\n", b.name.c_str(), over_tol, covered);
      }
    }
  }
}

}  // namespace
}  // namespace pcphong

namespace pcphong {
namespace {

// Rendering is deterministic: the same scene gives bit-identical images across runs and thread
// counts (each band of rows is one thread's, and each pixel sees the triangles in scene order).
TEST(Determinism, BitIdenticalAcrossRunsAndThreadCounts) {
  auto cpu = make_renderer("cpu");
  for (const char* name : {"nearplane", "tiny", "corridor"}) {
    const Scene scene = find_builtin_scene(name)->make();
    const View view = make_view(scene, 0, {320, 240});
    for (const char* model : {"exact", "adaptive", "cubic"}) {
      RenderOptions o;
      o.model = model;
      o.threads = 1;
      const Image first = cpu->render(scene, view, o);
      for (int threads : {1, 2, 3, 7}) {
        o.threads = threads;
        const Image again = cpu->render(scene, view, o);
        ASSERT_EQ(std::memcmp(first.rgba.data(), again.rgba.data(), first.rgba.size() * sizeof(glm::vec4)), 0)
            << name << " " << model << " threads " << threads;
        ASSERT_EQ(first.depth, again.depth) << name << " " << model << " threads " << threads;
        ASSERT_EQ(first.covered, again.covered);
        // Each thread sets up the triangles on its own rows, some of them twice, or, in the frames of
        // fewer than 2048 triangles (nearplane, corridor), every triangle: each is counted once.
        ASSERT_EQ(first.metadata.at("triangles_rasterized"), again.metadata.at("triangles_rasterized"));
        const char* bands = threads == 1 ? "one thread" : std::string(name) == "tiny" ? "shares" : "queue";
        ASSERT_EQ(again.metadata.at("bands"), bands) << name << " threads " << threads;
      }
    }
  }
}

// A frame of fewer than 2,048 triangles is queued (every thread sets up every triangle and claims
// bands in turn) and drawn once, at its end; clipping can make more set-up records than there are
// triangles. Here 1,500 wide triangles each reach past the left and right sides of the view and
// are clipped into three: over 2,048 records a thread, still drawn whole, as one thread draws them.
TEST(Determinism, QueuedFrameOfMoreRecordsThanTrianglesIsDrawnWhole) {
  Scene scene = sphere_of_triangles(8);  // its material, camera (z = 2.6, towards -z) and light
  Mesh& m = scene.meshes[0];
  m = Mesh{};
  m.name = "wide";
  m.material = 0;
  for (int k = 0; k < 1500; ++k) {
    const float y = -1.0f + 2.0f * float(k) / 1500.0f, z = 0.001f * float(k % 7);
    const std::uint32_t base = std::uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {{-20.0f, y, z}, {20.0f, y, z}, {0.0f, y + 0.4f, z}});
    m.normals.insert(m.normals.end(), 3, glm::normalize(glm::vec3(0.1f * float(k % 5), 0.2f, 1.0f)));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  const View view = make_view(scene, 0, {320, 240});
  CpuRenderer cpu;
  RenderOptions o;
  o.colour8 = true;
  o.threads = 1;
  Image first;
  cpu.render_into(scene, view, o, first);
  ASSERT_GT(std::stoi(first.metadata.at("triangles_rasterized")), 2 * 2048);
  for (int threads : {2, 3}) {
    o.threads = threads;
    Image again;
    cpu.render_into(scene, view, o, again);
    ASSERT_EQ(again.metadata.at("bands"), "queue");
    ASSERT_EQ(first.rgba8, again.rgba8) << threads << " threads";
    ASSERT_EQ(first.depth, again.depth) << threads << " threads";
    ASSERT_EQ(first.metadata.at("triangles_rasterized"), again.metadata.at("triangles_rasterized"));
  }
}

// The threads' shares of the bands change from frame to frame (CpuRenderer::Pipeline::rebalance)
// and the image does not: with uneven shares fixed, and over frames that rebalance, two and three
// threads draw the one-thread frame, bit for bit, in both colour formats.
TEST(Determinism, BitIdenticalWhateverTheThreadsSharesOfTheBands) {
  for (const char* name : {"spheres", "tiny", "nearplane"}) {
    const Scene scene = find_builtin_scene(name)->make();
    const View view = make_view(scene, 0, {320, 240});
    for (bool colour8 : {false, true}) {
      RenderOptions o;
      o.colour8 = colour8;
      o.threads = 1;
      CpuRenderer one;
      Image first;
      one.render_into(scene, view, o, first);
      for (const std::vector<double>& shares : std::vector<std::vector<double>>{{0.8, 0.2}, {0.3, 0.7}, {0.5, 0.25, 0.25}}) {
        CpuRenderer cpu;
        cpu.fix_band_shares(shares);
        o.threads = int(shares.size());
        Image again;
        cpu.render_into(scene, view, o, again);
        ASSERT_EQ(first.rgba8, again.rgba8) << name << " " << shares[0];
        ASSERT_EQ(first.rgba.size(), again.rgba.size()) << name;
        if (!first.rgba.empty()) {  // float colour, bit for bit (no memcmp of the empty array's null)
          ASSERT_EQ(std::memcmp(first.rgba.data(), again.rgba.data(), first.rgba.size() * sizeof(glm::vec4)), 0) << name;
        }
        ASSERT_EQ(first.depth, again.depth) << name << " " << shares[0];
        ASSERT_EQ(first.metadata.at("triangles_rasterized"), again.metadata.at("triangles_rasterized")) << name;
      }
      CpuRenderer adapting;  // its shares follow its threads' times
      o.threads = 2;
      for (int frame = 0; frame < 6; ++frame) {
        Image again;
        adapting.render_into(scene, view, o, again);
        ASSERT_EQ(first.rgba8, again.rgba8) << name << " frame " << frame;
        ASSERT_EQ(first.depth, again.depth) << name << " frame " << frame;
      }
    }
  }
}

}  // namespace
}  // namespace pcphong
