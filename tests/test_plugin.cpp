// The renderer plug-in ABI (include/pcphong/renderer_plugin.h): the built-in CPU renderer through it
// equals its C++ face; the affine example plug-in equals the built-in affine bit for bit; every
// broken rule (tests/plugins/bad_plugin.c) is a RenderError of one line naming the file and the
// cause, and leaves the caller's image as it was.
#include <gtest/gtest.h>

#include <cstring>

#include "cli/renderer_registry.h"
#include "core/plugin_renderer.h"
#include "core/renderer.h"
#include "cpu/cpu_renderer.h"
#include "cpu/models/tw_model.h"
#include "scene/builtin_scenes.h"
#include "test_scenes.h"

namespace pcphong {
namespace {

void expect_same(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.format, b.format) << what;
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  if (a.format == ColourFormat::Float)
    ASSERT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)), 0) << what;
  else
    ASSERT_TRUE(a.rgba8 == b.rgba8) << what;
  ASSERT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0) << what;
  ASSERT_EQ(a.covered, b.covered) << what;
  ASSERT_EQ(a.error_bound_lsb, b.error_bound_lsb) << what;
  ASSERT_EQ(a.texture_bound_lsb, b.texture_bound_lsb) << what;
  ASSERT_TRUE(a.primitive == b.primitive) << what;
}

RenderOptions options(const std::string& model, bool colour8) {
  RenderOptions o;
  o.model = model;
  o.colour8 = colour8;
  o.threads = 2;
  o.record_bounds = true;
  o.record_primitives = true;
  return o;
}

TEST(Plugin, TheBuiltinRendererThroughTheAbiEqualsItsCppFace) {
  const auto through_abi = make_renderer("cpu"), direct = make_cpu_renderer();
  for (const BuiltinScene& b : every_scene_test_scenes()) {
    const Scene scene = b.make();
    const View view = make_view(scene, 0, {320, 240});
    // The scenes drawn by name carry what the ABI adds for them (textures, alpha cutoff) whatever
    // the model: one model for those.
    const std::vector<const char*> models =
        b.in_builtin_set ? std::vector<const char*>{"exact", "affine", "cubic", "adaptive:0.5", "plane"} : std::vector<const char*>{"exact"};
    for (const char* model : models)
      for (bool colour8 : {false, true})
        expect_same(direct->render(scene, view, options(model, colour8)),
                    through_abi->render(scene, view, options(model, colour8)), b.name + " " + std::string(model));
  }
}

TEST(Plugin, TheAffineExamplePluginEqualsTheBuiltinAffineBitForBit) {
  const auto plugin = make_renderer(PCPHONG_AFFINE_PLUGIN), builtin = make_renderer("cpu");
  EXPECT_EQ(plugin->name(), "affine");
  for (const BuiltinScene& b : every_scene_test_scenes()) {
    const Scene scene = b.make();
    for (int camera : {kDefaultCamera, 0}) {
      const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : camera, {320, 240});
      for (bool colour8 : {false, true}) {
        const Image theirs = plugin->render(scene, view, options("exact" /* not passed to a plug-in */, colour8));
        expect_same(builtin->render(scene, view, options("affine", colour8)), theirs, b.name);
        EXPECT_EQ(theirs.metadata.at("model"), "affine");
        EXPECT_EQ(theirs.metadata.at("plugin"), PCPHONG_AFFINE_PLUGIN);
      }
    }
  }
}

TEST(Plugin, AGoodPluginFillsTheImageAndReportsItsFrameTime) {
  const auto r = make_renderer(PCPHONG_TEST_PLUGINS "/bad_good.so");
  const Scene scene = find_builtin_scene("spheres")->make();
  const Image im = r->render(scene, make_view(scene, 0, {64, 48}), {});
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.covered[im.index(32, 24)], 1);
  EXPECT_EQ(im.rgba[im.index(32, 24)], glm::vec4(0.5f));
  EXPECT_EQ(im.depth[0], 1.0f);
  EXPECT_GE(std::stod(im.metadata.at("frame_ms")), 0.0);
  EXPECT_EQ(im.metadata.at("renderer"), "grey-square");
}

// ABI version 2 added the material inputs and the topology at the end of the scene: a version-1
// plug-in still loads and draws a scene without them, and one with them (vertex colours, points
// and lines) is refused in one line naming the scene.
TEST(Plugin, AVersion1PluginDrawsUntexturedScenesAndRefusesTexturedOnes) {
  const auto r = make_renderer(PCPHONG_TEST_PLUGINS "/bad_version1.so");
  const Scene plain = find_builtin_scene("spheres")->make();
  EXPECT_EQ(r->render(plain, make_view(plain, 0, {64, 48}), {}).width, 64);
  for (const char* name : {"vertex-colours", "points-and-lines"}) {
    const Scene scene = find_builtin_scene(name)->make();
    try {
      r->render(scene, make_view(scene, 0, {64, 48}), {});
      FAIL() << "a version-1 plug-in drew " << name;
    } catch (const RenderError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("ABI version-1 plug-in cannot draw the textures, vertex colours, points and lines of '" + std::string(name) + "'"),
                std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

// A frame lent without a coverage array is covered where its alpha is above 0, as pcphong reads
// Mesa's framebuffer (and as the built-in renderer lends its frame).
TEST(Plugin, AFrameWithoutCoverageIsCoveredWhereItsAlphaIsAboveZero) {
  const Scene scene = find_builtin_scene("spheres")->make();
  const View view = make_view(scene, 0, {64, 48});
  const Image with = make_renderer(PCPHONG_TEST_PLUGINS "/bad_good.so")->render(scene, view, {});
  for (bool colour8 : {false, true}) {
    RenderOptions o;
    o.colour8 = colour8;  // the float frame converted to 8 bits: coverage from its own alpha
    const Image without = make_renderer(PCPHONG_TEST_PLUGINS "/bad_alpha_coverage.so")->render(scene, view, o);
    EXPECT_EQ(without.covered, with.covered) << colour8;
    std::size_t covered = 0;
    for (std::uint8_t c : without.covered) covered += c;
    EXPECT_GT(covered, 0u);
  }
}

// The built-in renderer's C++ face draws without coverage (render_list) and reads it from alpha
// after (render_into): covered exactly where a fragment was written, the pixels whose depth is
// below the cleared 1 (a fragment passes GL_LESS only below it), on every built-in scene.
TEST(Plugin, TheBuiltinRendererIsCoveredWhereItWroteAFragment) {
  const auto cpu = make_cpu_renderer();
  for (const BuiltinScene& b : every_scene_test_scenes()) {
    const Scene scene = b.make();
    for (bool colour8 : {false, true})
      for (bool records : {false, true}) {  // the fast path's kernel, and the one that records ids
        RenderOptions o = options("exact", colour8);
        o.record_bounds = o.record_primitives = records;
        const Image im = cpu->render(scene, make_view(scene, 0, {320, 240}), o);
        ASSERT_EQ(im.covered.size(), im.pixel_count()) << b.name;
        std::size_t covered = 0;
        for (std::size_t i = 0; i < im.pixel_count(); ++i) {
          ASSERT_EQ(im.covered[i], im.depth[i] < 1.0f ? 1 : 0) << b.name << " pixel " << i;
          if (records) {
            ASSERT_EQ(im.primitive[i].primitive != PrimitiveId::kNone, im.covered[i] == 1) << b.name << " pixel " << i;
          }
          covered += im.covered[i];
        }
        EXPECT_GT(covered, 1000u) << b.name;
      }
  }
}

// Loading or rendering with `file` throws a RenderError of one line naming the file and `cause`.
void expect_rejected(const std::string& file, const std::string& cause) {
  const std::string path = PCPHONG_TEST_PLUGINS "/" + file;
  const Scene scene = find_builtin_scene("spheres")->make();
  Image frame(8, 8);
  frame.metadata["untouched"] = "yes";
  try {
    make_renderer(path)->render_into(scene, make_view(scene, 0, {64, 48}), {}, frame);
    ADD_FAILURE() << file << " was accepted";
  } catch (const RenderError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path, 0), 0u) << m;
    EXPECT_NE(m.find(cause), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_EQ(frame.width, 8) << file;  // a rejected frame leaves the image as it was
  EXPECT_EQ(frame.metadata.count("untouched"), 1u) << file;
}

TEST(Plugin, EachBrokenRuleIsOneLineNamingTheFileAndTheCause) {
  expect_rejected("bad_abi.so", "plug-in ABI version 3, this pcphong takes 1 or 2");
  expect_rejected("bad_no_entry.so", "no pcphong_renderer_plugin_entry symbol");
  expect_rejected("bad_create.so", "create failed: no licence for this renderer");
  expect_rejected("bad_render.so", "render failed: the GPU model ran out of registers");
  expect_rejected("bad_size.so", "bad frame: 32x48 for a 64x48 view");
  expect_rejected("bad_nan.so", "bad frame: pixel (32, 24): colour is not finite");
  expect_rejected("bad_depth.so", "bad frame: pixel (0, 24): depth 2.000000 outside [0, 1]");
  expect_rejected("bad_coverage.so", "bad frame: pixel (3, 24): coverage 2, not 0 or 1");
  expect_rejected("bad_name.so", "names itself 'cpu', a built-in renderer's name");
  expect_rejected("missing.so", "no such plug-in file");
}

TEST(Plugin, AFileThatCannotBeLoadedIsRejected) {
  try {
    make_renderer(PCPHONG_TEST_PLUGINS "/../CMakeFiles");  // a directory, not a library
    ADD_FAILURE() << "a directory was loaded";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load"), std::string::npos) << e.what();
  }
}

TEST(Plugin, TheBuiltinDescriptorRejectsAnUnknownOption) {
  const Scene scene = find_builtin_scene("spheres")->make();
  RenderOptions o;
  o.renderer_options = {"colour=purple"};
  try {
    make_renderer("cpu")->render(scene, make_view(scene, 0, {32, 24}), o);
    ADD_FAILURE() << "an unknown option was accepted";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown option 'colour=purple'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcphong
