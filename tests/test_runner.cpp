// The runner's parts (docs/runner.md): the worker's messages carry a scene, view and options bit
// for bit; an isolated renderer draws what the in-process one draws; the baselines judge as
// deqp-runner's do and refuse what they cannot read.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli/common.h"
#include "cli/isolated_renderer.h"
#include "cli/renderer_registry.h"
#include "cli/run_status.h"
#include "core/scene_wire.h"
#include "scene/builtin_scenes.h"
#include "test_scenes.h"
#include "scene/gltf_io.h"

namespace pcphong::cli {
namespace {

namespace fs = std::filesystem;

template <class T, class A>
bool same_bytes(const std::vector<T, A>& a, const std::vector<T, A>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_scene(const Scene& a, const Scene& b) {
  // The encoding is exact, so encoding the decoded scene gives the same bytes again.
  EXPECT_EQ(nlohmann::json::to_cbor(scene_to_json(a)), nlohmann::json::to_cbor(scene_to_json(b)));
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_TRUE(same_bytes(a.meshes[i].positions, b.meshes[i].positions));
    EXPECT_TRUE(same_bytes(a.meshes[i].normals, b.meshes[i].normals));
    EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
  }
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i)
    EXPECT_EQ(std::memcmp(&a.instances[i].world, &b.instances[i].world, sizeof(glm::dmat4)), 0);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i)
    EXPECT_EQ(std::memcmp(&a.lights[i].position, &b.lights[i].position, sizeof(glm::dvec3)), 0);
  EXPECT_EQ(a.cameras.size(), b.cameras.size());
  EXPECT_EQ(a.warnings, b.warnings);
}

TEST(SceneWire, EveryBuiltinSceneCrossesBitForBit) {
  for (const BuiltinScene& s : every_scene_test_scenes()) {
    const Scene scene = s.make();
    const auto bytes = nlohmann::json::to_cbor(scene_to_json(scene));
    expect_same_scene(scene, scene_from_json(nlohmann::json::from_cbor(bytes)));
    const View view = make_view(scene, 0, {320, 240});
    const View back = view_from_json(nlohmann::json::from_cbor(nlohmann::json::to_cbor(view_to_json(view))));
    EXPECT_EQ(std::memcmp(&view.view, &back.view, sizeof view.view), 0) << s.name;
    EXPECT_EQ(std::memcmp(&view.projection, &back.projection, sizeof view.projection), 0) << s.name;
    EXPECT_EQ(view.viewport.width, back.viewport.width);
  }
}

TEST(SceneWire, AKhronosSceneCrossesBitForBit) {
  const std::string path = PCPHONG_SHARED_SCENES "/khronos/Suzanne/Suzanne.gltf";
  if (!fs::exists(path)) GTEST_SKIP() << "no " << path << " (the shared scenes are absent)";
  const Scene scene = load_gltf(path);
  expect_same_scene(scene, scene_from_json(nlohmann::json::from_cbor(nlohmann::json::to_cbor(scene_to_json(scene)))));
}

TEST(SceneWire, OptionsCrossWhole) {
  RenderOptions o;
  o.model = "rate:4", o.exact_edges = false, o.precision = Precision::Double, o.threads = 3;
  o.record_bounds = o.record_primitives = o.colour8 = true;
  o.interp = Interp::Gouraud, o.backend = "osmesa", o.driver = "softpipe", o.renderer_options = {"a=1", "b=2"};
  const RenderOptions b = options_from_json(nlohmann::json::from_cbor(nlohmann::json::to_cbor(options_to_json(o))));
  EXPECT_EQ(options_to_json(b), options_to_json(o));
}

TEST(SceneWire, AMalformedMessageIsAnError) {
  EXPECT_THROW(scene_from_json(nlohmann::json{{"name", "x"}}), std::runtime_error);
  nlohmann::json j = scene_to_json(find_builtin_scene("tiny")->make());
  j["meshes"][0]["positions"] = nlohmann::json::binary({1, 2, 3, 4, 5});  // not a whole vec3
  EXPECT_THROW(scene_from_json(j), std::runtime_error);
}

void expect_same_image(const Image& a, const Image& b, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.format, b.format) << what;
  EXPECT_TRUE(same_bytes(a.rgba, b.rgba)) << what;
  EXPECT_TRUE(a.rgba8 == b.rgba8) << what;
  EXPECT_TRUE(same_bytes(a.depth, b.depth)) << what;
  EXPECT_EQ(a.covered, b.covered) << what;
  EXPECT_TRUE(same_bytes(a.error_bound_lsb, b.error_bound_lsb)) << what;
  EXPECT_TRUE(a.primitive == b.primitive) << what;
  EXPECT_EQ(a.metadata.at("renderer"), b.metadata.at("renderer")) << what;
}

Isolation isolated() { return {true, 60, 0, PCPHONG_BINARY}; }

// Every built-in scene in both colour formats, with and without bounds and triangle ids, into one
// reused frame, as conform reuses its frames; the worker draws each frame in pcphong's memory,
// copying none of its arrays back (docs/runner.md, "Frames").
void expect_isolated_draws_the_same(const std::string& renderer) {
  const auto direct = make_renderer(renderer), isolated_renderer = make_isolated_renderer(renderer, isolated());
  EXPECT_EQ(isolated_renderer->name(), renderer);
  Image frame;
  for (const BuiltinScene& s : every_scene_test_scenes()) {
    const Scene scene = s.make();
    for (bool colour8 : {false, true})
      for (bool extras : {true, false}) {
        const View view = make_view(scene, 0, extras ? ViewportSize{160, 120} : ViewportSize{96, 64});
        RenderOptions o;
        o.model = "adaptive:1", o.colour8 = colour8, o.record_bounds = o.record_primitives = extras;
        isolated_renderer->render_into(scene, view, o, frame);
        const std::string what = s.name + " " + renderer + (colour8 ? " 8-bit" : " float") + (extras ? " with bounds" : "");
        expect_same_image(direct->render(scene, view, o), frame, what);
        EXPECT_EQ(frame.metadata.count("frame_copied"), 0u) << what << ": " << frame.metadata["frame_copied"];
        EXPECT_TRUE(frame.depth.empty() || shared_block_at(frame.depth.data())) << what;
      }
  }
}

TEST(Isolation, AnIsolatedCpuRendererDrawsWhatTheInProcessOneDraws) { expect_isolated_draws_the_same("cpu"); }

// In the Mesa suite: a GL context in this process (./test runs the Mesa* tests without leak checks).
TEST(MesaIsolation, AnIsolatedMesaDrawsWhatTheInProcessOneDraws) { expect_isolated_draws_the_same("mesa"); }

TEST(Isolation, ARendererThatCannotLoadIsItsOwnError) {
  try {
    make_isolated_renderer(PCPHONG_TEST_PLUGINS "/bad_abi.so", isolated());
    FAIL() << "a plug-in of another ABI version loaded";
  } catch (const WorkerFailure&) {
    FAIL() << "a load error reported as a worker failure";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("plug-in ABI version 3"), std::string::npos) << e.what();
  }
}

TEST(Isolation, ACrashIsAWorkerFailureAndTheNextRenderRunsInAFreshWorker) {
  const auto r = make_isolated_renderer(PCPHONG_TEST_PLUGINS "/misbehaving.so", isolated());
  const Scene scene = find_builtin_scene("tiny")->make();
  const View view = make_view(scene, 0, {64, 48});
  RenderOptions o;
  o.renderer_options = {"misbehave=segv_third"};
  r->render(scene, view, o);
  r->render(scene, view, o);
  try {
    r->render(scene, view, o);
    FAIL() << "the third render returned";
  } catch (const WorkerFailure& e) {
    EXPECT_EQ(e.kind, WorkerFailureKind::Crash);
    // "died of SIGSEGV", or under AddressSanitizer (./test's sanitizer build), whose handler
    // reports the SEGV and exits 1, "exited with status 1 ... AddressSanitizer: SEGV".
    EXPECT_NE(std::string(e.what()).find("SEGV"), std::string::npos) << e.what();
  }
  EXPECT_EQ(r->render(scene, view, o).width, 64);  // a fresh worker: its first render
}

TEST(RunStatus, TheBaselineJudgesAsDeqpRunnerDoes) {
  const fs::path dir = fs::temp_directory_path() / ("pcphong-baseline-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "e.csv") << "# known\na,m,fail\nb,m,crash  # a comment\n";
  std::ofstream(dir / "f.txt") << "^c,\n";
  Baseline b;
  b.read_expectations((dir / "e.csv").string());
  b.read_flakes((dir / "f.txt").string());
  EXPECT_EQ(b.judge(Status::Fail, "a", "m"), Status::ExpectedFail);
  EXPECT_EQ(b.judge(Status::Crash, "a", "m"), Status::Crash);        // expected fail, crashed: unexpected
  EXPECT_EQ(b.judge(Status::Pass, "b", "m"), Status::UnexpectedPass);  // the baseline is stale
  EXPECT_EQ(b.judge(Status::Fail, "c", "m"), Status::KnownFlake);
  EXPECT_EQ(b.judge(Status::Pass, "c", "m"), Status::Pass);
  EXPECT_EQ(b.judge(Status::Warn, "d", "m"), Status::Warn);
  std::ofstream(dir / "dup.csv") << "a,m,fail\na,m,warn\n";
  std::ofstream(dir / "bad.csv") << "a,m\n";
  std::ofstream(dir / "pass.csv") << "a,m,pass\n";
  std::ofstream(dir / "re.txt") << "(\n";
  for (const char* f : {"dup.csv", "bad.csv", "pass.csv"}) EXPECT_THROW(Baseline().read_expectations((dir / f).string()), UsageError) << f;
  EXPECT_THROW(Baseline().read_skips((dir / "re.txt").string()), UsageError);
  EXPECT_THROW(Baseline().read_skips((dir / "none.txt").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(RunStatus, TheMostSevereStatusChoosesTheExitCode) {
  // piglit's order, pass < warn < fail < timeout < crash; then resource and error; successes 0.
  const std::vector<Status> rising = {Status::Pass, Status::Warn, Status::Fail, Status::UnexpectedPass,
                                      Status::Timeout, Status::Crash, Status::Resource, Status::Error};
  for (std::size_t i = 1; i < rising.size(); ++i) EXPECT_LT(severity(rising[i - 1]), severity(rising[i]));
  for (Status s : {Status::Skip, Status::ExpectedFail, Status::KnownFlake, Status::Flake}) {
    EXPECT_TRUE(is_success(s));
    EXPECT_LT(severity(s), severity(Status::Pass));
  }
  EXPECT_EQ(exit_code(Status::Crash), 6);
  EXPECT_EQ(exit_code(Status::Timeout), 7);
  EXPECT_EQ(exit_code(Status::Resource), 8);
  EXPECT_EQ(exit_code(Status::UnexpectedPass), 9);
  for (Status s : all_statuses()) EXPECT_EQ(parse_status(status_name(s)), s);
}

TEST(RunStatus, FailuresCsvListsWhatMakesTheRunGreen) {
  const std::string csv = failures_csv({{"a", "m", Status::Fail, Status::Fail},
                                        {"b", "m", Status::Pass, Status::Pass},
                                        {"c", "m", Status::Crash, Status::ExpectedFail},
                                        {"d", "m", Status::Fail, Status::Flake},
                                        {"e", "m", Status::Fail, Status::KnownFlake},
                                        {"f", "m", Status::Skip, Status::Skip}});
  EXPECT_NE(csv.find("\na,m,fail\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nc,m,crash\n"), std::string::npos) << csv;
  for (const char* absent : {"b,", "d,", "e,", "f,"}) EXPECT_EQ(csv.find(std::string("\n") + absent), std::string::npos) << csv;
}

}  // namespace
}  // namespace pcphong::cli
