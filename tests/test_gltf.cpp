// glTF loading: every Khronos scene, the hard cases checked against values worked out by hand
// or read from the file, and malformed files that must give one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/view.h"
#include "scene/gltf_io.h"
#include "temp_dir.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kKhronos = fs::path(PCPHONG_SHARED_SCENES) / "khronos";

std::size_t triangles_drawn(const Scene& s) {
  std::size_t n = 0;
  for (const Instance& i : s.instances) n += s.meshes[i.mesh].indices.size() / 3;
  return n;
}

fs::path khronos_file(const std::string& model) {
  for (const char* ext : {".gltf", ".glb"}) {
    const fs::path p = kKhronos / model / (model + ext);
    if (fs::exists(p)) return p;
  }
  return {};
}

#define REQUIRE_KHRONOS()                                                                \
  if (!fs::exists(kKhronos)) GTEST_SKIP() << "SKIPPED: " << kKhronos << " is absent"

// Triangle counts from ../shared/scenes/khronos/INDEX.md ("drawn" where instances repeat meshes).
TEST(Khronos, EverySceneLoadsWithTheIndexTriangleCount) {
  REQUIRE_KHRONOS();
  const std::map<std::string, std::size_t> expected = {
      {"Box", 12}, {"BoxInterleaved", 12}, {"Cameras", 2}, {"Duck", 4212}, {"LightsPunctualLamp", 6000},
      {"MetalRoughSpheresNoTextures", 1040409}, {"MultiUVTest", 12}, {"NegativeScaleTest", 7724},
      {"OrientationTest", 524}, {"SimpleMeshes", 2}, {"SimpleSparseAccessor", 12}, {"Suzanne", 3936},
      {"Triangle", 1}, {"TriangleWithoutIndices", 1}, {"TwoSidedPlane", 2}, {"VC", 8383}};
  std::size_t seen = 0;
  for (const auto& entry : fs::directory_iterator(kKhronos)) {
    if (!entry.is_directory()) continue;
    const fs::path f = khronos_file(entry.path().filename().string());
    if (f.empty()) continue;
    ++seen;
    const Scene s = load_gltf(f.string());
    auto it = expected.find(entry.path().filename().string());
    ASSERT_NE(it, expected.end()) << "a scene the test does not know: " << f;
    EXPECT_EQ(triangles_drawn(s), it->second) << f;
  }
  EXPECT_EQ(seen, expected.size());
}

TEST(Khronos, SparseAccessorIsApplied) {
  REQUIRE_KHRONOS();
  // The file's sparse block replaces vertices 8, 10, 12, (1,1,0), (3,1,0), (5,1,0) in the dense
  // data, by (1,2,0), (3,3,0), (5,4,0) (read from SimpleSparseAccessor.bin, bytes 240-283).
  const Scene s = load_gltf(khronos_file("SimpleSparseAccessor").string());
  int found = 0;
  for (const glm::vec3& p : s.meshes[0].positions)
    found += p == glm::vec3(1, 2, 0) || p == glm::vec3(3, 3, 0) || p == glm::vec3(5, 4, 0);
  EXPECT_GT(found, 3);  // each appears in several triangles (flat normals unshare vertices)
  for (const glm::vec3& p : s.meshes[0].positions)
    for (const glm::vec3 replaced : {glm::vec3(1, 1, 0), glm::vec3(3, 1, 0), glm::vec3(5, 1, 0)}) EXPECT_NE(p, replaced);
  const Bounds b = world_bounds(s);
  EXPECT_EQ(b.max.y, 4.0);  // the accessor's max
}

TEST(Khronos, InterleavedBoxEqualsThePlainBox) {
  REQUIRE_KHRONOS();
  const Scene a = load_gltf(khronos_file("Box").string()), b = load_gltf(khronos_file("BoxInterleaved").string());
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  EXPECT_EQ(a.meshes[0].positions, b.meshes[0].positions);
  EXPECT_EQ(a.meshes[0].normals, b.meshes[0].normals);
  EXPECT_EQ(a.meshes[0].indices, b.meshes[0].indices);
}

TEST(Khronos, NegativeScaleInstancesAreMirrored) {
  REQUIRE_KHRONOS();
  const Scene s = load_gltf(khronos_file("NegativeScaleTest").string());
  int mirrored = 0;
  for (const Instance& i : s.instances) mirrored += glm::determinant(glm::dmat3(i.world)) < 0.0;
  EXPECT_GT(mirrored, 0);
  EXPECT_LT(mirrored, int(s.instances.size()));
}

TEST(Khronos, CamerasAndPunctualLights) {
  REQUIRE_KHRONOS();
  const Scene cams = load_gltf(khronos_file("Cameras").string());
  ASSERT_EQ(cams.cameras.size(), 2u);
  int ortho = 0;
  for (const Camera& c : cams.cameras) ortho += c.projection == Camera::Projection::Orthographic;
  EXPECT_EQ(ortho, 1);
  const Scene lamp = load_gltf(khronos_file("LightsPunctualLamp").string());
  EXPECT_EQ(lamp.lights.size(), 5u);
  for (const Light& l : lamp.lights) EXPECT_EQ(l.type, Light::Type::Point);
}

// glTF 2.0 3.10.1: a viewport of another aspect than the camera's aspectRatio is not stretched by
// default (the viewport's aspect, yfov kept); --camera-aspect scene takes aspectRatio as given.
TEST(Gltf, CameraAspectRatioStretchesOnlyWhenAskedTo) {
  Scene s;
  Camera c;
  c.yfov = 0.8;
  c.aspect = 2.0;
  c.znear = 0.1;
  c.zfar = 10.0;
  s.cameras.push_back(c);
  const ViewportSize size{640, 480};
  const double t = 1.0 / std::tan(0.4);
  const View kept = make_view(s, 0, size);
  EXPECT_DOUBLE_EQ(kept.projection[1][1], t);
  EXPECT_DOUBLE_EQ(kept.projection[0][0], t / (640.0 / 480.0));
  const View stretched = make_view(s, 0, size, {}, CameraAspect::Scene);
  EXPECT_DOUBLE_EQ(stretched.projection[1][1], t);
  EXPECT_DOUBLE_EQ(stretched.projection[0][0], t / 2.0);
  // The scene's own camera is not changed by the choice.
  EXPECT_EQ(s.cameras[0].aspect, 2.0);
}

// ---- Synthetic files written by the tests.

struct Doc {
  json j;
  std::vector<unsigned char> bin;
  int add_view(const void* data, std::size_t size, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t at = bin.size();
    bin.resize(at + size);
    std::memcpy(bin.data() + at, data, size);
    json v = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    j["bufferViews"].push_back(v);
    return int(j["bufferViews"].size()) - 1;
  }
  int add_accessor(int view, int count, int component, const char* type) {
    j["accessors"].push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return int(j["accessors"].size()) - 1;
  }
  std::string write(const fs::path& dir, const std::string& name) {
    j["asset"] = {{"version", "2.0"}};
    j["buffers"] = {{{"uri", name + ".bin"}, {"byteLength", bin.size()}}};
    std::ofstream(dir / (name + ".bin"), std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    std::ofstream(dir / (name + ".gltf")) << j.dump();
    return (dir / (name + ".gltf")).string();
  }
};

// Four vertices of a unit quad in z = 0, with +z normals; one primitive of `mode` over `indices`.
Doc quad_doc(const std::vector<std::uint16_t>& indices, int mode, bool normals = true) {
  Doc d;
  const float pos[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const float nrm[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  json attrs = {{"POSITION", d.add_accessor(d.add_view(pos, sizeof pos), 4, 5126, "VEC3")}};
  if (normals) attrs["NORMAL"] = d.add_accessor(d.add_view(nrm, sizeof nrm), 4, 5126, "VEC3");
  const int idx = d.add_accessor(d.add_view(indices.data(), indices.size() * 2), int(indices.size()), 5123, "SCALAR");
  d.j["meshes"] = {{{"primitives", {{{"attributes", attrs}, {"indices", idx}, {"mode", mode}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  d.j["scenes"] = {{{"nodes", {0}}}};
  d.j["scene"] = 0;
  return d;
}

TEST(Gltf, TriangleStripIsConvertedWithAlternatingWinding) {
  TempDir t;
  const Scene s = load_gltf(quad_doc({0, 1, 3, 2}, 5).write(t.path, "strip"));
  EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 3, 3, 1, 2}));
}

TEST(Gltf, TriangleFanIsConverted) {
  TempDir t;
  const Scene s = load_gltf(quad_doc({0, 1, 2, 3}, 6).write(t.path, "fan"));
  EXPECT_EQ(s.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(Gltf, PointsLinesLoopsAndStripsBecomeListsWithoutAWarning) {
  TempDir t;
  struct Case {
    int mode;
    Topology topology;
    std::vector<std::uint32_t> indices;
  };
  const Case cases[] = {{0, Topology::Points, {0, 1, 2, 3}},
                        {1, Topology::Lines, {0, 1, 2, 3}},
                        {2, Topology::Lines, {0, 1, 1, 2, 2, 3, 3, 0}},  // LINE_LOOP closes
                        {3, Topology::Lines, {0, 1, 1, 2, 2, 3}}};        // LINE_STRIP
  for (const Case& c : cases) {
    const Scene s = load_gltf(quad_doc({0, 1, 2, 3}, c.mode).write(t.path, "mode" + std::to_string(c.mode)));
    ASSERT_EQ(s.meshes.size(), 1u) << c.mode;
    EXPECT_EQ(s.meshes[0].topology, c.topology) << c.mode;
    EXPECT_EQ(s.meshes[0].indices, c.indices) << c.mode;
    EXPECT_TRUE(s.meshes[0].lit) << c.mode;
    EXPECT_TRUE(s.warnings.empty()) << c.mode;
  }
}

TEST(Gltf, PointsAndLinesWithoutNormalsAreUnlitNotFlatShaded) {
  TempDir t;
  const Scene s = load_gltf(quad_doc({0, 1, 2, 3}, 1, false).write(t.path, "unlit"));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_FALSE(s.meshes[0].lit);
  EXPECT_EQ(s.meshes[0].positions.size(), 4u);  // not expanded per primitive, as flat triangles are
  EXPECT_EQ(s.meshes[0].normals, std::vector<glm::vec3>(4, glm::vec3(0.0f)));
}

TEST(Gltf, MissingNormalsBecomeFlatNormals) {
  TempDir t;
  Doc d = quad_doc({0, 1, 2, 0, 2, 3}, 4, false);
  const Scene s = load_gltf(d.write(t.path, "flat"));
  ASSERT_EQ(s.meshes[0].normals.size(), 6u);
  for (const glm::vec3& n : s.meshes[0].normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(Gltf, ByteStrideInterleavedAttributes) {
  TempDir t;
  Doc d;
  const float inter[24] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 9, 9, 9, 9, 9, 9};
  const int view = d.add_view(inter, sizeof inter, 24);
  const int pos = d.add_accessor(view, 3, 5126, "VEC3");
  const int nrm = d.add_accessor(view, 3, 5126, "VEC3");
  d.j["accessors"][nrm]["byteOffset"] = 12;
  const std::uint8_t idx[3] = {0, 1, 2};
  const int ia = d.add_accessor(d.add_view(idx, 3), 3, 5121, "SCALAR");
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", ia}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  d.j["scenes"] = {{{"nodes", {0}}}};
  const Scene s = load_gltf(d.write(t.path, "stride"));
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].normals[2], glm::vec3(0, 0, 1));
}

TEST(Gltf, NodeHierarchyComposesMatrices) {
  TempDir t;
  Doc d = quad_doc({0, 1, 2}, 4);
  d.j["nodes"] = {{{"children", {1}}, {"translation", {1, 2, 3}}}, {{"mesh", 0}, {"scale", {2, 2, -2}}}};
  const Scene s = load_gltf(d.write(t.path, "tree"));
  ASSERT_EQ(s.instances.size(), 1u);
  const glm::dvec4 p = s.instances[0].world * glm::dvec4(1, 1, 1, 1);
  EXPECT_EQ(p, glm::dvec4(3, 4, 1, 1));
  EXPECT_LT(glm::determinant(glm::dmat3(s.instances[0].world)), 0.0);
}

// Malformed input: one line naming the file and the cause.
void expect_error(const std::string& path, const std::string& cause) {
  try {
    load_gltf(path);
    FAIL() << "no error for " << path;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(cause), std::string::npos) << what;
  }
}

TEST(GltfErrors, InvalidJson) {
  TempDir t;
  std::ofstream(t.path / "bad.gltf") << "{ \"asset\": ";
  expect_error((t.path / "bad.gltf").string(), "bad.gltf");
}

TEST(GltfErrors, MissingBin) {
  TempDir t;
  const std::string p = quad_doc({0, 1, 2}, 4).write(t.path, "nobin");
  fs::remove(t.path / "nobin.bin");
  expect_error(p, "nobin");
}

TEST(GltfErrors, AccessorPastItsBuffer) {
  TempDir t;
  Doc d = quad_doc({0, 1, 2}, 4);
  d.j["accessors"][0]["count"] = 400;
  expect_error(d.write(t.path, "past"), "runs past");
}

TEST(GltfErrors, IndexOutOfRange) {
  TempDir t;
  expect_error(quad_doc({0, 1, 7}, 4).write(t.path, "index"), "out of range");
}

TEST(GltfErrors, NodeCycle) {
  TempDir t;
  Doc d = quad_doc({0, 1, 2}, 4);
  d.j["nodes"] = {{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}};
  expect_error(d.write(t.path, "cycle"), "cycle");
}

TEST(GltfErrors, NoSuchFile) { expect_error("/nonexistent/scene.gltf", "no such file"); }

TEST(GltfErrors, UnknownPrimitiveMode) {
  TempDir t;
  expect_error(quad_doc({0, 1, 2}, 7).write(t.path, "mode7"), "unknown primitive mode 7");
}

}  // namespace
}  // namespace pcphong
