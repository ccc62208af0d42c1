// The command line as a user meets it: malformed glTF/GLB files built here give one line on
// stderr naming the file and the cause, exit code 4, and no output file; bad command lines give
// exit code 5 and one line naming the flag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "scene/builtin_scenes.h"
#include "scene/gltf_io.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CliRun {
  int code = -1;
  std::string out, err;
};

// Runs build/pcphong with `args`, capturing stdout and stderr.
CliRun pcphong(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(PCPHONG_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pcphong_cli_" + std::to_string(getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A valid one-triangle file to corrupt: positions, normals, u16 indices in one .bin.
    base_ = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
             {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
             {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                            {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                            {{"bufferView", 2}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
             {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                              {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 36}},
                              {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 6}}}},
             {"buffers", {{{"uri", "tri.bin"}, {"byteLength", 80}}}}};
    const float data[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::uint16_t idx[4] = {0, 1, 2, 0};
    bin_.resize(80);
    std::memcpy(bin_.data(), data, 72);
    std::memcpy(bin_.data() + 72, idx, 8);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_gltf(const json& j, const std::vector<unsigned char>& bin, const std::string& name = "bad.gltf") {
    std::ofstream(dir_ / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    std::ofstream(dir_ / name) << j.dump();
    return (dir_ / name).string();
  }
  std::string write_bytes(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return (dir_ / name).string();
  }
  // A GLB of the base document with its binary chunk, then `edit` applied to the raw bytes.
  std::string write_glb(const std::function<void(std::string&)>& edit) {
    json j = base_;
    j["buffers"] = {{{"byteLength", bin_.size()}}};
    std::string js = j.dump();
    while (js.size() % 4) js += ' ';
    std::string out(12, '\0');
    auto put = [&](std::size_t at, std::uint32_t v) { std::memcpy(&out[at], &v, 4); };
    std::memcpy(&out[0], "glTF", 4);
    put(4, 2);
    std::string chunk(8, '\0');
    std::uint32_t len = std::uint32_t(js.size()), type = 0x4E4F534A;
    std::memcpy(&chunk[0], &len, 4);
    std::memcpy(&chunk[4], &type, 4);
    out += chunk + js;
    len = std::uint32_t(bin_.size());
    type = 0x004E4942;
    std::memcpy(&chunk[0], &len, 4);
    std::memcpy(&chunk[4], &type, 4);
    out += chunk + std::string(bin_.begin(), bin_.end());
    put(8, std::uint32_t(out.size()));
    edit(out);
    return write_bytes("bad.glb", out);
  }

  // The contract: exit code 4, one line naming the file and containing `cause`, no output file.
  void expect_file_error(const std::string& path, const std::string& cause) {
    const fs::path output = dir_ / "out.png";
    const CliRun r = pcphong("render '" + path + "' -o '" + output.string() + "'", dir_);
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(fs::path(path).filename().string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cause), std::string::npos) << "expected '" << cause << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(output));
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
  }

  fs::path dir_;
  json base_;
  std::vector<unsigned char> bin_;
};

TEST_F(BadInput, TheBaseFileIsValid) {
  const CliRun r = pcphong("render '" + write_gltf(base_, bin_) + "' -o '" + (dir_ / "ok.png").string() + "'", dir_);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "ok.png"));
}

TEST_F(BadInput, EmptyFile) { expect_file_error(write_bytes("empty.gltf", ""), "empty.gltf"); }
TEST_F(BadInput, InvalidJson) { expect_file_error(write_bytes("bad.gltf", "{ \"asset\": { \"version\": 2.0 ,, }"), "bad.gltf"); }
TEST_F(BadInput, TruncatedJson) {
  const std::string full = base_.dump();
  expect_file_error(write_bytes("cut.gltf", full.substr(0, full.size() / 2)), "cut.gltf");
}
TEST_F(BadInput, MissingBin) {
  const std::string p = write_gltf(base_, bin_);
  fs::remove(dir_ / "tri.bin");
  expect_file_error(p, "tri.bin");
}
TEST_F(BadInput, ShortBuffer) {
  std::vector<unsigned char> short_bin(bin_.begin(), bin_.begin() + 40);
  expect_file_error(write_gltf(base_, short_bin), "bad.gltf");
}
TEST_F(BadInput, BufferViewPastItsBuffer) {
  json j = base_;
  j["bufferViews"][2]["byteOffset"] = 76;
  j["bufferViews"][2]["byteLength"] = 64;
  expect_file_error(write_gltf(j, bin_), "bad.gltf");
}
TEST_F(BadInput, AccessorPastItsBufferView) {
  json j = base_;
  j["accessors"][0]["count"] = 4;
  expect_file_error(write_gltf(j, bin_), "runs past its bufferView");
}
TEST_F(BadInput, IndexOutOfRange) {
  std::vector<unsigned char> b = bin_;
  const std::uint16_t bad = 9;
  std::memcpy(b.data() + 74, &bad, 2);
  expect_file_error(write_gltf(base_, b), "out of range");
}
TEST_F(BadInput, CountThatWouldNeedAbsurdMemory) {
  json j = base_;
  j["accessors"][0]["count"] = 2147483647;
  expect_file_error(write_gltf(j, bin_), "runs past its bufferView");
}
TEST_F(BadInput, NodeGraphWithACycle) {
  json j = base_;
  j["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
  expect_file_error(write_gltf(j, bin_), "cycle");
}
TEST_F(BadInput, UnsupportedRequiredExtension) {
  json j = base_;
  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  expect_file_error(write_gltf(j, bin_), "KHR_draco_mesh_compression");
}
TEST_F(BadInput, NaNInANodeMatrix) {
  json j = base_;
  std::string s = j.dump();
  s.replace(s.find("{\"mesh\":0}"), 10, "{\"mesh\":0,\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,NaN,0,0,1]}");
  expect_file_error(write_bytes("nan.gltf", s), "nan.gltf");
}
TEST_F(BadInput, NaNInPositions) {
  std::vector<unsigned char> b = bin_;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(b.data() + 4, &nan, 4);
  expect_file_error(write_gltf(base_, b), "NaN");
}
TEST_F(BadInput, PositionOfTheWrongType) {
  json j = base_;
  j["accessors"][0]["type"] = "VEC2";
  expect_file_error(write_gltf(j, bin_), "float VEC3");
}
TEST_F(BadInput, MeshIndexOutOfRange) {
  json j = base_;
  j["nodes"][0]["mesh"] = 7;
  expect_file_error(write_gltf(j, bin_), "bad.gltf");
}
TEST_F(BadInput, MaterialIndexOutOfRange) {
  json j = base_;
  j["meshes"][0]["primitives"][0]["material"] = 3;
  expect_file_error(write_gltf(j, bin_), "bad.gltf");
}
TEST_F(BadInput, CameraWithZeroNearPlane) {
  json j = base_;
  j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.0}}}}};
  j["nodes"][0]["camera"] = 0;
  expect_file_error(write_gltf(j, bin_), "bad.gltf");
}
TEST_F(BadInput, StrideSmallerThanAnElement) {
  json j = base_;
  j["bufferViews"][0]["byteStride"] = 4;
  expect_file_error(write_gltf(j, bin_), "bad.gltf");
}
TEST_F(BadInput, SparseIndexOutOfRange) {
  json j = base_;
  std::vector<unsigned char> b = bin_;
  // Sparse block: one index (u16 = 50) and one VEC3 value, appended to the buffer.
  const std::uint16_t at = 50;
  const float v[3] = {1, 1, 1};
  b.resize(96);
  std::memcpy(b.data() + 80, &at, 2);
  std::memcpy(b.data() + 84, v, 12);
  j["buffers"][0]["byteLength"] = 96;
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 2}});
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 84}, {"byteLength", 12}});
  j["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 3}, {"componentType", 5123}}}, {"values", {{"bufferView", 4}}}};
  expect_file_error(write_gltf(j, b), "sparse index");
}
TEST_F(BadInput, GlbWrongMagic) {
  expect_file_error(write_glb([](std::string& s) { s[0] = 'X'; }), "wrong magic");
}
TEST_F(BadInput, GlbWrongVersion) {
  expect_file_error(write_glb([](std::string& s) { s[4] = 7; }), "version");
}
TEST_F(BadInput, GlbLengthFieldDisagreesWithTheFile) {
  expect_file_error(write_glb([](std::string& s) { s.resize(s.size() - 4); }), "length");
}
TEST_F(BadInput, GlbJsonChunkLengthPastTheEnd) {
  expect_file_error(write_glb([](std::string& s) {
                      const std::uint32_t huge = 0x7FFFFFF0u;
                      std::memcpy(&s[12], &huge, 4);
                    }),
                    "chunk length");
}
TEST_F(BadInput, GlbTruncatedHeader) { expect_file_error(write_bytes("short.glb", "glTF\x02"), "truncated"); }
TEST_F(BadInput, NoSuchFile) { expect_file_error((dir_ / "absent.gltf").string(), "no such file"); }

// A base colour texture whose image is bad: the scene file, the image and the cause, exit 4.
json with_image(json j, const std::string& uri) {
  j["meshes"][0]["primitives"][0]["material"] = 0;
  json material;
  material["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 0;
  j["materials"] = json::array({material});
  j["textures"] = {{{"source", 0}}};
  j["images"] = {{{"uri", uri}}};
  return j;
}
TEST_F(BadInput, MissingImage) { expect_file_error(write_gltf(with_image(base_, "gone.png"), bin_), "gone.png"); }
TEST_F(BadInput, CorruptImage) {
  write_bytes("bad.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(30, 'x'));
  expect_file_error(write_gltf(with_image(base_, "bad.png"), bin_), "image 0 ('bad.png')");
}
TEST_F(BadInput, EmptyImage) {
  write_bytes("empty.png", "");
  expect_file_error(write_gltf(with_image(base_, "empty.png"), bin_), "empty");
}
TEST_F(BadInput, ImageOfAnUnknownFormat) {
  expect_file_error(write_gltf(with_image(base_, "data:image/png;base64,R0lGODlhAQABAAAAACw="), bin_), "not a PNG or JPEG file");
}
TEST_F(BadInput, UnknownSamplerValue) {
  json j = with_image(base_, "x.png");
  j["textures"][0]["sampler"] = 0;
  j["samplers"] = {{{"magFilter", 1}}};
  write_bytes("x.png", "");
  expect_file_error(write_gltf(j, bin_), "unknown magFilter 1");
}

// ---- Bad command lines: exit code 5 and one line naming the flag.

class BadCommandLine : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  void expect_usage_error(const std::string& args, const std::string& flag) {
    const CliRun r = pcphong(args, dir_);
    EXPECT_EQ(r.code, 5) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << "expected '" << flag << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  }
  fs::path dir_ = fs::temp_directory_path() /
                 ("pcphong_cli_usage_" + std::to_string(getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
};

TEST_F(BadCommandLine, UnknownFlag) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --frobnicate", "--frobnicate"); }
TEST_F(BadCommandLine, BadSize) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --size 640by480", "--size"); }
TEST_F(BadCommandLine, ZeroSize) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --size 0x480", "--size"); }
TEST_F(BadCommandLine, UnknownModel) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --model cubik", "--model"); }
TEST_F(BadCommandLine, BadModelParameter) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --model subdiv:0", "--model"); }
TEST_F(BadCommandLine, UnknownBackend) { expect_usage_error("reference spheres -o " + (dir_ / "x.png").string() + " --backend glx", "--backend"); }
TEST_F(BadCommandLine, UnknownDriver) { expect_usage_error("reference spheres -o " + (dir_ / "x.png").string() + " --driver swrast", "--driver"); }
TEST_F(BadCommandLine, UnknownScene) { expect_usage_error("render nosuchscene -o " + (dir_ / "x.png").string(), "nosuchscene"); }
TEST_F(BadCommandLine, CameraOutOfRange) { expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --camera 9", "--camera"); }
TEST_F(BadCommandLine, ViewportOutsideTheFramebuffer) {
  expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --size 64x48 --viewport 10,10,60,20", "--viewport");
}
TEST_F(BadCommandLine, NoSubcommand) { expect_usage_error("", "subcommand"); }

// One camera option, validated alike by every subcommand that draws: an index the scene does not
// have (every built-in scene has one camera) is one line naming --camera, exit 5, and nothing written.
TEST_F(BadCommandLine, CameraOutOfRangeInEverySubcommand) {
  const std::string out = (dir_ / "out").string();
  for (const std::string& args : std::vector<std::string>{
           "render spheres -o " + out + ".png --camera 5", "reference spheres -o " + out + ".png --camera 5",
        "info spheres --camera 5", "compare spheres --camera 5 --out " + out, "conform spheres --camera 5 --out " + out,
        "bench spheres --camera 5 --repeat 1 --json " + out + ".json", "compare spheres --camera 0,5",
        "compare corridor --camera 1"}) {
    expect_usage_error(args, "--camera");
    EXPECT_FALSE(fs::exists(out)) << args;
    EXPECT_FALSE(fs::exists(out + ".png")) << args;
    EXPECT_FALSE(fs::exists(out + ".json")) << args;
  }
}
TEST_F(BadCommandLine, CameraValueThatNamesSeveralViewsWhereOneIsDrawn) {
  for (const char* v : {"all", "scene", "0,1"})
    expect_usage_error("render spheres -o " + (dir_ / "x.png").string() + " --camera " + v, "--camera");
  expect_usage_error("info spheres --camera all", "--camera");
}
TEST_F(BadCommandLine, CameraValueOfNoKnownForm) {
  expect_usage_error("compare spheres --camera frist", "--camera");
  expect_usage_error("compare spheres --camera -1", "--camera");
}
TEST_F(BadCommandLine, OldCamerasOptionPointsToTheNewOne) { expect_usage_error("compare spheres --cameras all", "--camera"); }

// Every threshold and count is range-checked, with the same one-line error and exit 5.
TEST_F(BadCommandLine, ThresholdsAndCountsOutOfRange) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"compare spheres --fail -1", "--fail"},          {"compare spheres --warn -3", "--warn"},
      {"compare spheres --failpercent 200", "--failpercent"}, {"compare spheres --warnpercent -1", "--warnpercent"},
      {"compare spheres --coverpercent 101", "--coverpercent"}, {"compare spheres --hardfail nan", "--hardfail"},
      {"trade spheres --repeat 0", "--repeat"},         {"bench spheres --repeat 0", "--repeat"},
      {"conform spheres --repeat 0", "--repeat"},       {"scaling --repeat 0", "--repeat"},
      {"trade spheres --threads 0", "--threads"},       {"scaling --threads 65", "--threads"},
      {"compare spheres --threads -1", "--threads"},    {"bench spheres --threads 0", "--threads"},
      {"error-table --pixels 2", "--pixels"},           {"error-table --ratios 0", "--ratios"},
      {"scaling --sizes 0", "--sizes"},                 {"conform spheres --shard 3/2", "--shard"},
      {"bench spheres --repeat 1.5", "--repeat"}};
  for (const auto& [args, flag] : cases) {
    const CliRun r = pcphong(args, dir_);
    EXPECT_EQ(r.code, 5) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << args << ": " << r.err;
  }
}

// In the Mesa suite: it creates a GL context (in the child), so the sanitizer run checks it without
// leak detection, as the other Mesa tests (./test).
TEST(Mesa, CompareWithAnOffCentreViewportPasses) {
  const fs::path dir = fs::temp_directory_path() / ("pcphong_cli_viewport_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const CliRun r = pcphong("compare nearplane --camera first --size 160x120 --viewport 20,10,100,80", dir);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Cli, HelpListsTheExitCodes) {
  const fs::path dir = fs::temp_directory_path() / ("pcphong_cli_help_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const CliRun r = pcphong("--help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("5 usage error"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pcphong
