// The wide shade kernel (cpu/shade_wide.h) equals the scalar code bit for bit: every built-in
// scene, every model, every SIMD target this machine runs, colour, depth, coverage, bounds and
// triangle ids alike; and the 8-bit colour path (Image::rgba8) holds to_rgba8 of the float colour
// on every target. The 8-bit frames are the fast path's, without bounds or ids: their t_w is the
// shade stage's own (InlineTw) where the model allows, so they also show it equals fill()'s.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <tuple>
#include <utility>

#include "cli/renderer_registry.h"
#include "core/lighting.h"
#include "core/renderer.h"
#include "cpu/draw.h"
#include "cpu/draw_list.h"
#include "cpu/models/tw_model.h"
#include "cpu/shade_wide.h"
#include "cpu/texture_sample.h"
#include "scene/builtin_scenes.h"
#include "scene/mipmap.h"
#include "test_scenes.h"

namespace pcphong {
namespace {

Image render(const Scene& scene, const View& view, const std::string& model, const std::string& target,
             bool colour8 = false, bool records = true) {
  set_simd_target(target);
  RenderOptions o;
  o.colour8 = colour8;
  o.model = model;
  o.threads = 2;
  o.record_bounds = !colour8 && records;  // 8-bit: what compare and bench draw, t_w computed in the shade kernel
  o.record_primitives = !colour8 && records;
  return make_renderer("cpu")->render(scene, view, o);
}

// A textured pixel is lit by the wide target's LightMaterialPixels (shade_inputs.cpp stages it),
// its coefficients its own: the metallic-roughness texture's exponent per pixel, occlusion and
// emission (textured-corridor), mapped normals on double-sided tiles (normal-mapped), discards
// (alpha-mask), blending (alpha-blend), the scalar code's colour bit for bit, in float and 8-bit frames, at models
// that light each pixel, at rate:N, whose long spans' pixels take their points' light sums in
// the same batches (CoarseSums, blended too), and at gouraud, whose pixels take the vertices'.
// Without bounds and ids its reads on llvmpipe's float path (sRGB, MIRRORED_REPEAT) are the wide
// target's too (texture_sample_wide-inl.h), a run of pixels of one plan at a time: the checker's
// trilinear minification and magnification, and the corridor's and the tiles' other textures.
TEST(Wide, EveryTargetLightsTexturedPixelsAsTheScalarCode) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const char* name : {"textured-corridor", "normal-mapped", "alpha-mask", "alpha-blend", "checker", "vertex-colours"})
    scenes.emplace_back(name, find_builtin_scene(name)->make());
  // And the corridor with every map one image under one sampler through one set of coordinates, as
  // real scenes' maps mostly are:
  // slots read through the same coordinates share their LODs, and on the same path their plans
  // (shade_inputs_batch.cpp, find_twins).
  Scene alike = find_builtin_scene("textured-corridor")->make();
  for (Texture& t : alike.textures) t = alike.textures[0];
  for (Material& m : alike.materials)
    for (TextureRef* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.occlusion_texture, &m.emissive_texture})
      r->texcoord = 0;
  scenes.emplace_back("textured-corridor (maps alike)", std::move(alike));
  // And the checker behind a smaller copy of itself in its own plane, drawn first, so that its long
  // spans pass the depth test in part (rate:N's sums are then taken by index: CoarseSpanSums).
  Scene hidden = find_builtin_scene("checker")->make();
  Instance copy = hidden.instances.front();
  copy.world = copy.world * glm::scale(glm::dmat4(1.0), glm::dvec3(0.6));
  hidden.instances.insert(hidden.instances.begin(), copy);
  scenes.emplace_back("checker (half hidden)", std::move(hidden));
  for (const auto& [name, scene] : scenes) {
    const View view = make_view(scene, 0, {200, 150});
    for (const char* model : {"exact", "affine", "plane", "gouraud", "cubic", "rate:2", "rate:8"})
      for (const auto& [colour8, records] : {std::pair{false, true}, std::pair{false, false}, std::pair{true, false}}) {
        const Image scalar = render(scene, view, model, "scalar", colour8, records);
        for (const std::string& target : targets) {
          const Image wide = render(scene, view, model, target, colour8, records);
          const std::string what = name + " " + model + " " + target + (colour8 ? " 8-bit" : "") +
                                   (records ? "" : " without bounds");
          if (colour8) ASSERT_TRUE(scalar.rgba8 == wide.rgba8) << what;
          else ASSERT_EQ(std::memcmp(scalar.rgba.data(), wide.rgba.data(), scalar.rgba.size() * sizeof(glm::vec4)), 0) << what;
          ASSERT_EQ(std::memcmp(scalar.depth.data(), wide.depth.data(), scalar.depth.size() * sizeof(float)), 0) << what;
          ASSERT_EQ(scalar.error_bound_lsb, wide.error_bound_lsb) << what;
          ASSERT_EQ(scalar.texture_bound_lsb, wide.texture_bound_lsb) << what;
        }
      }
  }
  set_simd_target("auto");
}

// The wide texture kernels (texture_sample_wide-inl.h) against the scalar sampler, bit for bit, on
// every target, for every wrap, filter and mip mode, linear and sRGB, POT and NPOT: QuadLodsRow
// against quad_lod of a row of quads on random planes (minified and magnified, perspective and
// not), and SampleRun, on the float and the 8-bit path, a run of alike plans at a time as shade_inputs.cpp calls it,
// against sample_texture at random coordinates, some NaN, huge or negative.
TEST(Wide, TextureReadsAndLodsEqualTheScalarSampler) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  std::mt19937 rng(27);
  auto bytes = [&](int w, int h) {
    std::vector<std::uint8_t> rgba(std::size_t(w) * std::size_t(h) * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t(i < 1024 ? i / 4 + (i % 4) * 61 : rng() & 255);
    return rgba;
  };
  const TextureImage images[] = {mip_chain("pot", 16, 16, bytes(16, 16)), mip_chain("npot", 12, 10, bytes(12, 10))};
  auto fma_plane = [](const float (&p)[3], int x, int y) { return std::fma(p[2], float(y), std::fma(p[1], float(x), p[0])); };
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  constexpr int kQuads = 40, kPixels = 2 * kQuads;
  std::size_t reads = 0;
  for (const std::string& target : targets) {
    set_simd_target(target);
    auto staging = std::make_unique<ShadeStaging>();
    set_wide_kernels(*staging, WideDraw{});
    ASSERT_TRUE(staging->quad_lods && staging->sample_run) << target;
    for (const TextureImage& image : images)
      for (const Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat})
        for (const Filter min : {Filter::Nearest, Filter::Linear})
          for (const Filter mag : {Filter::Nearest, Filter::Linear})
            for (const MipFilter mip : {MipFilter::None, MipFilter::Nearest, MipFilter::Linear})
              for (const bool perspective : {false, true}) {
                const Sampler smp{wrap, wrap == Wrap::Repeat ? Wrap::MirroredRepeat : wrap, mag, min, mip};
                const TextureView view = texture_view(image);
                // Planes whose scale runs from many texels a pixel to a fraction of one.
                const float scale = std::pow(2.0f, 4.0f * unit(rng) - 4.0f);
                const CoordPlanes planes{{1.0f, 0.01f * unit(rng), 0.01f * unit(rng)},
                                         {unit(rng), scale * unit(rng), scale * unit(rng)},
                                         {unit(rng), scale * unit(rng), scale * unit(rng)},
                                         perspective};
                const int qx0 = 4 * int(rng() % 50), qy = 2 * int(rng() % 50);
                std::vector<QuadLod> wide(kQuads + 16), scalar(kQuads);
                staging->quad_lods(planes, view, smp, qx0, qy, kQuads, wide.data());
                for (int q = 0; q < kQuads; ++q) {
                  QuadCoords c;
                  const int xs[3] = {qx0 + 2 * q, qx0 + 2 * q + 1, qx0 + 2 * q}, ys[3] = {qy, qy, qy + 1};
                  for (int i = 0; i < 3; ++i) {
                    const float w = perspective ? 1.0f / fma_plane(planes.oow, xs[i], ys[i]) : 1.0f;
                    c.s[i] = perspective ? fma_plane(planes.s, xs[i], ys[i]) * w : fma_plane(planes.s, xs[i], ys[i]);
                    c.t[i] = perspective ? fma_plane(planes.t, xs[i], ys[i]) * w : fma_plane(planes.t, xs[i], ys[i]);
                  }
                  scalar[std::size_t(q)] = quad_lod(view, smp, c);
                  const QuadLod& a = scalar[std::size_t(q)], &b = wide[std::size_t(q)];
                  ASSERT_TRUE(a.minified == b.minified && a.level0 == b.level0 && a.level1 == b.level1 &&
                              std::bit_cast<std::uint32_t>(a.fraction) == std::bit_cast<std::uint32_t>(b.fraction))
                      << target << " " << image.name << " quad " << q;
                }
                for (const bool srgb : {false, true}) {
                  std::vector<float> s(kPixels + 16), t(kPixels + 16), fraction(kPixels + 16), out[4];
                  for (std::vector<float>& o : out) o.resize(kPixels + 16);
                  for (int j = 0; j < kPixels; ++j) {
                    s[std::size_t(j)] = 3.0f * unit(rng), t[std::size_t(j)] = 3.0f * unit(rng);
                    if (j % 17 == 5) s[std::size_t(j)] = std::nanf("");
                    if (j % 19 == 7) t[std::size_t(j)] = 3e9f * unit(rng);
                  }
                  auto plan_of = [&](int j) {
                    const int q = j / 2;
                    return read_plan(view, smp, srgb, scalar[std::size_t(q)], scalar[std::size_t(q ^ 1)]);
                  };
                  int from = 0;
                  ReadPlan run = plan_of(0);
                  auto read_run = [&](int n) {
                    float* const at[4] = {out[0].data() + from, out[1].data() + from, out[2].data() + from, out[3].data() + from};
                    staging->sample_run(view, smp, srgb, run, s.data() + from, t.data() + from, fraction.data() + from, n, at);
                  };
                  for (int j = 0; j < kPixels; ++j) {
                    const ReadPlan plan = plan_of(j);
                    if (!plan.alike(run)) read_run(j - from), from = j, run = plan;
                    fraction[std::size_t(j)] = plan.fraction;
                  }
                  read_run(kPixels - from);
                  for (int j = 0; j < kPixels; ++j, ++reads) {
                    const int q = j / 2;
                    const glm::vec4 c = sample_texture(view, smp, srgb, s[std::size_t(j)], t[std::size_t(j)], scalar[std::size_t(q)],
                                                       scalar[std::size_t(q ^ 1)]);
                    for (int k = 0; k < 4; ++k)
                      ASSERT_EQ(std::bit_cast<std::uint32_t>(c[k]), std::bit_cast<std::uint32_t>(out[k][std::size_t(j)]))
                          << target << " " << image.name << (srgb ? " sRGB" : "") << " pixel " << j << " channel " << k
                          << " at " << s[std::size_t(j)] << ", " << t[std::size_t(j)];
                  }
                }
              }
  }
  set_simd_target("auto");
  EXPECT_GT(reads, 10000u);
}

TEST(Wide, EveryTargetEqualsTheScalarCodeOnEveryBuiltinSceneAndModel) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  std::vector<std::string> models = model_names();
  models.push_back("plane-noperspective");
  std::size_t pixels = 0;
  // Every built-in scene, and one seen through an orthographic camera (the kernel is compiled for
  // each projection: shade_wide.h, WideDraw).
  // A scene all of whose draws have material inputs is left out (the span kernel draws none of
  // them; their lighting's wide twin has the test above).
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const BuiltinScene& b : every_scene_test_scenes()) {
    Scene scene = b.make();
    bool wide = false;
    for (const Instance& i : scene.instances) wide = wide || !uses_material_inputs(scene, scene.meshes[std::size_t(i.mesh)]);
    if (wide) scenes.emplace_back(b.name, std::move(scene));
  }
  Scene ortho = find_builtin_scene("spheres")->make();
  ortho.cameras[0].projection = Camera::Projection::Orthographic;
  ortho.cameras[0].xmag = 4.0;
  ortho.cameras[0].ymag = 3.0;
  ortho.cameras[0].zfar = 100.0;
  scenes.emplace_back("spheres (orthographic)", std::move(ortho));
  // And two turned inside out (each triangle's winding reversed) with every material
  // double-sided, so that what shows is back faces, lit with their normals negated (Light in
  // shade_wide.cpp, as shade.cpp does): corridor's walls, spans of many pixels, and
  // tiny's near side, spans of a pixel or two, with its far side, now front faces, drawn between
  // them and hidden.
  for (const char* open : {"corridor", "tiny"}) {
    Scene two_sided = find_builtin_scene(open)->make();
    for (Material& m : two_sided.materials) m.double_sided = true;
    for (Mesh& m : two_sided.meshes)
      for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) std::swap(m.indices[i + 1], m.indices[i + 2]);
    scenes.emplace_back(std::string(open) + " (inside out, double-sided)", std::move(two_sided));
  }
  for (const auto& [name, scene] : scenes) {
    const View view = make_view(scene, 0, {320, 240});
    if (name == "spheres (orthographic)") {
      ASSERT_EQ(view.resolved.projection, Camera::Projection::Orthographic);
    }
    for (const std::string& model : models) {
      const Image scalar = render(scene, view, model, "scalar");
      for (const std::string& target : targets) {
        const Image wide = render(scene, view, model, target);
        ASSERT_EQ(std::memcmp(scalar.rgba.data(), wide.rgba.data(), scalar.rgba.size() * sizeof(glm::vec4)), 0)
            << name << " " << model << " " << target;
        ASSERT_EQ(std::memcmp(scalar.depth.data(), wide.depth.data(), scalar.depth.size() * sizeof(float)), 0)
            << name << " " << model << " " << target;
        ASSERT_EQ(scalar.covered, wide.covered) << name << " " << model << " " << target;
        ASSERT_EQ(scalar.error_bound_lsb, wide.error_bound_lsb) << name << " " << model << " " << target;
        ASSERT_TRUE(scalar.primitive == wide.primitive) << name << " " << model << " " << target;
      }
      // An 8-bit frame holds the float frame's colours converted, except where a draw blends over
      // it: blending reads the frame's stored, rounded values (shade.h, blend_over).
      if (scene_blends(scene)) continue;
      FrameArray<Rgba8> expected(scalar.pixel_count());
      for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = to_rgba8(scalar.rgba[i]);
      std::vector<std::string> every = {"scalar"};
      every.insert(every.end(), targets.begin(), targets.end());
      for (const std::string& target : every) {
        const Image eight = render(scene, view, model, target, true);
        ASSERT_EQ(eight.format, ColourFormat::Unorm8);
        ASSERT_TRUE(eight.rgba.empty());
        ASSERT_TRUE(eight.rgba8 == expected) << name << " " << model << " " << target << " (8-bit colour)";
        ASSERT_EQ(std::memcmp(scalar.depth.data(), eight.depth.data(), scalar.depth.size() * sizeof(float)), 0);
        ASSERT_EQ(scalar.covered, eight.covered);
      }
      for (std::uint8_t c : scalar.covered) pixels += c;
    }
  }
  set_simd_target("auto");
  std::printf("scalar and %zu wide target(s) agree on %zu shaded pixels\n", targets.size(), pixels);
}

// Pixels beyond their span's ends take eq. 4 in every model (models/polynomial.h); the slivers
// have many, in spans of a few pixels: every target equals the scalar code there too.
TEST(Wide, EveryTargetEqualsTheScalarCodeBeyondTheSpanEnds) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  for (const Scene& scene : {sliver_scene(), flat_sliver_scene()}) {
    const View view = make_view(scene, 0, {640, 480});
    for (const std::string model : {"quadratic", "piecewise", "cubic", "minimax:2", "minimax:4", "adaptive:0.5", "newton", "subdiv:8"}) {
      const Image scalar = render(scene, view, model, "scalar");
      for (const std::string& target : targets) {
        const Image wide = render(scene, view, model, target), eight = render(scene, view, model, target, true);
        ASSERT_EQ(std::memcmp(scalar.rgba.data(), wide.rgba.data(), scalar.rgba.size() * sizeof(glm::vec4)), 0) << model << " " << target;
        for (std::size_t i = 0; i < eight.pixel_count(); ++i)
          ASSERT_TRUE(eight.rgba8[i] == to_rgba8(scalar.rgba[i])) << model << " " << target << " (8-bit colour) at pixel " << i;
      }
    }
  }
  set_simd_target("auto");
}

// Colours wait in the staging (ShadeStaging: staged pixels, and vectors held until four are lit
// together, across spans and triangles lit alike), yet a later triangle's colour must land last
// where it covers an earlier one's pixels. Stacks of small triangles of one to tens of pixels a
// span, each drawn just after and in front of the one before, shifted a little and with other
// normals (another colour), so that what waits is overdrawn while it waits: every target equals
// the scalar code, which writes each pixel as it is shaded.
// A scene of one empty mesh named `name`, to be filled, with sphere_of_triangles' material, camera
// (z = 2.6, towards -z) and light.
Scene empty_mesh_scene(const char* name) {
  Scene scene = sphere_of_triangles(8);
  scene.meshes[0] = Mesh{};
  scene.meshes[0].name = name;
  scene.meshes[0].material = 0;
  return scene;
}

Scene overlapping_stacks() {
  Scene scene = empty_mesh_scene("stacks");
  Mesh& m = scene.meshes[0];
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), size(0.01f, 0.12f);
  for (int stack = 0; stack < 400; ++stack) {
    const glm::vec3 at(unit(random), 0.8f * unit(random), 0.0f);
    const float s = size(random);
    for (int layer = 0; layer < 4; ++layer) {  // later layers nearer the camera
      const glm::vec3 o = at + glm::vec3(0.2f * s * float(layer), 0.1f * s * float(layer), 0.02f * float(layer));
      const glm::vec3 n = glm::normalize(glm::vec3(0.5f * unit(random), 0.5f * unit(random), 1.0f));
      const std::uint32_t base = std::uint32_t(m.positions.size());
      m.positions.insert(m.positions.end(), {o, o + glm::vec3(s, 0.0f, 0.0f), o + glm::vec3(0.3f * s, s, 0.0f)});
      m.normals.insert(m.normals.end(), {n, glm::normalize(n + glm::vec3(0.3f, 0, 0)), glm::normalize(n + glm::vec3(0, 0.3f, 0))});
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
  }
  return scene;
}

TEST(Wide, LaterTrianglesColoursLandLastWhereTheyOverlap) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  const Scene scene = overlapping_stacks();
  for (const int width : {320, 800}) {
    const View view = make_view(scene, 0, {width, width * 3 / 4});
    for (const std::string model : {"exact", "cubic", "plane", "rate:2", "rate:8", "gouraud"}) {
      const Image scalar = render(scene, view, model, "scalar");
      for (const std::string& target : targets) {
        const Image wide = render(scene, view, model, target), eight = render(scene, view, model, target, true);
        const std::string where = model + " " + target + " " + std::to_string(width);
        ASSERT_EQ(std::memcmp(scalar.rgba.data(), wide.rgba.data(), scalar.rgba.size() * sizeof(glm::vec4)), 0) << where;
        ASSERT_TRUE(scalar.primitive == wide.primitive) << where;
        for (std::size_t i = 0; i < eight.pixel_count(); ++i)
          ASSERT_TRUE(eight.rgba8[i] == to_rgba8(scalar.rgba[i])) << where << " (8-bit colour) at pixel " << i;
      }
    }
  }
  set_simd_target("auto");
}

// Pairs of thin triangles of a few pixels a row, the second drawn just behind the first but
// tilted through it, so that part of it shows: a bound of its depth that missed its near end
// would leave it hidden (HiddenRows).
Scene tilted_pairs() {
  Scene scene = empty_mesh_scene("pairs");
  Mesh& m = scene.meshes[0];
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int pair = 0; pair < 600; ++pair) {
    const glm::vec3 at(unit(random), 0.8f * unit(random), 0.0f);
    const float tilt = pair % 2 ? 0.004f : -0.004f;  // near end right, or left
    for (const float behind : {0.0f, 0.001f}) {
      const std::uint32_t base = std::uint32_t(m.positions.size());
      const glm::vec3 o = at - glm::vec3(0.0f, 0.0f, behind);
      m.positions.insert(m.positions.end(), {o + glm::vec3(0, 0, behind > 0 ? -tilt : 0), o + glm::vec3(0.025f, 0.0f, behind > 0 ? tilt : 0),
                                             o + glm::vec3(0.01f, 0.06f, 0.0f)});
      const glm::vec3 n = glm::normalize(glm::vec3(0.3f * unit(random), 0.3f * unit(random), 1.0f));
      m.normals.insert(m.normals.end(), {n, n, n});
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
  }
  return scene;
}

// A small triangle's rows are shaded together (WideRowsKernel, shade_wide_rows-inl.h) where the
// frame records neither bounds nor ids and t_w is inline (exact, affine; rate:N and adaptive:TOL,
// whose short spans are lit at every pixel, adaptive's queue of long spans shaded first) or the
// varyings come from the planes (plane, plane-noperspective): the built-in scene of
// such triangles at sizes where its spans are a few pixels (2-8), rows of one vector of lanes and
// of two (a triangle of 9 to 32 rows in a band), and spheres seen through an orthographic camera, in float and 8-bit frames, equal the
// scalar code on every target; so do its layers drawn outside in, where the kernel leaves
// triangles it shows hidden before finding their ends. (Mutated, the kernel fails this: its depth
// left unwritten, each lane's row taken from the first table alone, or the hidden test's plane
// bound taken at the rows' left ends only.)
// `shells` with the checker's texture on every layer, read through coordinates from its positions,
// and with `colours` a vertex colour of its own at each vertex: small textured triangles, whose
// rows are staged together (stage_deferred_rows).
Scene textured_shells(bool colours) {
  Scene s = find_builtin_scene("shells")->make();
  const Scene checker = find_builtin_scene("checker")->make();
  s.images = checker.images;
  s.textures = checker.textures;
  for (Material& m : s.materials) m.base_color_texture = {0, 0};
  for (Mesh& m : s.meshes) {
    for (const glm::vec3& p : m.positions) {
      m.texcoords[0].push_back({3.0f * p.x + p.z, 3.0f * p.y - p.z});
      if (colours) m.colors.push_back({0.5f + 0.5f * std::sin(7.0f * p.x), 0.75f, 0.5f + 0.5f * std::cos(5.0f * p.y), 1.0f});
    }
  }
  return s;
}

TEST(Wide, SmallTrianglesRowsTogetherEqualTheScalarCode) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  Scene ortho = find_builtin_scene("spheres")->make();
  ortho.cameras[0].projection = Camera::Projection::Orthographic;
  ortho.cameras[0].xmag = 4.0;
  ortho.cameras[0].ymag = 3.0;
  ortho.cameras[0].zfar = 100.0;
  const Scene shells = find_builtin_scene("shells")->make();
  Scene front_first = shells;  // its layers drawn outside in: the inner ones' triangles hidden as they come (HiddenRows)
  std::reverse(front_first.instances.begin(), front_first.instances.end());
  const Scene pairs = tilted_pairs();
  const Scene textured = textured_shells(false), coloured = textured_shells(true);
  const std::vector<std::string> every = {"exact", "affine", "rate:4", "adaptive:1", "plane", "plane-noperspective"};
  const std::vector<std::string> some = {"exact", "plane"};
  const std::vector<std::string> textured_models = {"exact", "affine", "rate:4", "plane"};
  const std::vector<std::tuple<std::string, const Scene*, ViewportSize, const std::vector<std::string>*>> cases = {
      {"shells", &shells, {1280, 720}, &every}, {"shells (front first)", &front_first, {1920, 1080}, &some}, {"spheres (orthographic)", &ortho, {640, 480}, &every},
      {"tilted pairs", &pairs, {800, 600}, &some}, {"shells (textured)", &textured, {1280, 720}, &textured_models},
      {"shells (textured, vertex colours)", &coloured, {1280, 720}, &textured_models}};
  for (const auto& [name, scene, size, models] : cases) {
    const View view = make_view(*scene, 0, size);
    for (const std::string& model : *models) {
      const Image scalar = render(*scene, view, model, "scalar", false, false);
      for (const std::string& target : targets) {
        const std::string where = name + " " + model + " " + target + " " + std::to_string(size.width);
        const Image wide = render(*scene, view, model, target, false, false), eight = render(*scene, view, model, target, true);
        ASSERT_EQ(std::memcmp(scalar.rgba.data(), wide.rgba.data(), scalar.rgba.size() * sizeof(glm::vec4)), 0) << where;
        ASSERT_EQ(std::memcmp(scalar.depth.data(), wide.depth.data(), scalar.depth.size() * sizeof(float)), 0) << where;
        ASSERT_EQ(std::memcmp(scalar.depth.data(), eight.depth.data(), scalar.depth.size() * sizeof(float)), 0) << where;
        for (std::size_t i = 0; i < eight.pixel_count(); ++i)
          ASSERT_TRUE(eight.rgba8[i] == to_rgba8(scalar.rgba[i])) << where << " (8-bit colour) at pixel " << i;
      }
    }
  }
  set_simd_target("auto");
}

// The wide clears (ShadeStaging::clear, the bands' clear before drawing, and clear_stream, its
// non-temporal stores for the columns nothing draws) write what Image::clear writes to a frame
// drawn without coverage (Image::covered), and nothing outside its pixels, on every target, for
// ranges that do not fill whole vectors or lines, in both colour formats.
TEST(Wide, ClearEqualsImageClear) {
  const std::vector<std::string> targets = available_simd_targets();
  if (targets.empty()) GTEST_SKIP() << "SKIPPED: this CPU runs no wide target (AVX2 or AVX-512), only the scalar code";
  for (const std::string& target : targets)
    for (ColourFormat format : {ColourFormat::Float, ColourFormat::Unorm8}) {
      set_simd_target(target);
      ShadeStaging staging;
      set_wide_kernels(staging, WideDraw{});
      ASSERT_NE(staging.clear, nullptr) << target;
      ASSERT_NE(staging.clear_stream, nullptr) << target;
      const std::pair<std::size_t, std::size_t> ranges[] = {{0, 640 * 32}, {3, 1000}, {17, 18}, {5, 5}, {1, 47}, {16, 64}};
      for (const auto& [name, clear] : {std::pair{"clear", staging.clear}, std::pair{"clear_stream", staging.clear_stream}}) {
        for (const auto& [begin, end] : ranges) {
          Image want(40, 600, format), got(40, 600, format);
          for (Image* im : {&want, &got}) {  // something to overwrite
            im->covered.clear();
            for (std::size_t i = 0; i < im->pixel_count(); ++i) {
              im->depth[i] = 0.25f + float(i % 7);
              if (format == ColourFormat::Float) im->rgba[i] = glm::vec4(0.5f);
              else im->rgba8[i] = {1, 2, 3, 4};
            }
          }
          want.clear(begin, end);
          clear(got, begin, end);
          const std::string where = target + " " + name + " " + std::to_string(begin);
          EXPECT_EQ(std::memcmp(want.depth.data(), got.depth.data(), want.depth.size() * sizeof(float)), 0) << where;
          EXPECT_EQ(want.rgba8, got.rgba8) << where;
          EXPECT_TRUE(want.rgba == got.rgba) << where;  // empty for Unorm8: no memcmp of null
        }
      }
    }
  set_simd_target("auto");
}

// The vertex loop (transform_vertices, built for each target's vectors: cpu/transform.cpp) writes
// what the scalar functions give vertex by vertex: transform_vertex, to_window, the clip-volume
// test and snap. The vertices are the 'nearplane' scene's, whose boxes cross the near and side
// planes, and random ones in and around the view volume, behind the eye, on the eye plane (w = 0),
// huge and not finite, in numbers that leave partial vectors at the end of a block.
TEST(Wide, VertexLoopEqualsTheScalarFunctionsOnEveryTarget) {
  const Scene scene = find_builtin_scene("nearplane")->make();
  const View view = make_view(scene, 0, {321, 239});
  DrawList list = draw_list(scene, view);
  std::vector<glm::vec3> positions(list.items[0].mesh.positions.begin(), list.items[0].mesh.positions.end());
  std::vector<glm::vec3> normals(list.items[0].mesh.normals.begin(), list.items[0].mesh.normals.end());
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-30.0f, 30.0f);
  for (int i = 0; i < 1001; ++i) {
    positions.push_back({u(rng), u(rng), u(rng)});
    normals.push_back({u(rng), u(rng), u(rng)});
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (const glm::vec3& p : {glm::vec3(std::nanf(""), 0, 0), glm::vec3(inf, 1, 1), glm::vec3(3e38f, -3e38f, 1),
                             glm::vec3(0, 0, 0), glm::vec3(1e-30f, 0, 0)}) {
    positions.push_back(p);
    normals.push_back({0, 1, 0});
  }
  list.items[0].mesh.positions = positions;
  list.items[0].mesh.normals = normals;
  const std::vector<std::uint32_t> no_triangles;
  list.items[0].mesh.indices = no_triangles;
  std::vector<std::string> every = {"scalar"};
  for (const std::string& t : available_simd_targets()) every.push_back(t);
  std::size_t inside = 0;
  for (const std::string& target : every) {
    set_simd_target(target);
    InstanceVertices<float> v;
    prepare_instance(list, 0, v);
    transform_vertices(list, 0, 13, v);  // a partial block, then the rest from an odd start
    transform_vertices(list, 13, positions.size(), v);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const ClipVertex clip = transform_vertex(v.matrices, positions[i], normals[i]);
      WindowVertex want;
      to_window(clip, list.view.viewport, want);
      const Vec4<float>& c = clip.clip;
      // In the view volume, finite, and snapped within 32 bits (a tiny w_clip's 1 / w overflows).
      const bool fits = std::abs(std::rint(snap_units(want.x))) < float(1 << 30) &&
                        std::abs(std::rint(snap_units(want.y))) < float(1 << 30);
      const bool want_inside = outcode(c) == 0 && std::isfinite(c.x + c.y + c.z + c.w) && fits;
      ASSERT_EQ(std::memcmp(&want, &v.window[i], sizeof want), 0) << target << " vertex " << i;
      ASSERT_EQ(v.inside[i], want_inside) << target << " vertex " << i;
      if (!want_inside) continue;
      const FixedPoint p = snap(want.x, want.y);
      ASSERT_EQ(v.snapped[i].x, p.x) << target << " vertex " << i;
      ASSERT_EQ(v.snapped[i].y, p.y) << target << " vertex " << i;
      inside += target == "scalar";
    }
  }
  set_simd_target("auto");
  EXPECT_GT(inside, 100u);  // the test sees vertices that are snapped, and (below) ones that are not
  EXPECT_LT(inside, positions.size() - 100);
}

TEST(Wide, UnknownTargetsAreRefused) {
  EXPECT_THROW(set_simd_target("neon"), std::invalid_argument);
  set_simd_target("scalar");
  EXPECT_EQ(simd_target(), "scalar");
  set_simd_target("auto");
}

}  // namespace
}  // namespace pcphong
