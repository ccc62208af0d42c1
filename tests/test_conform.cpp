// pcphong conform and merge as a CI job meets them: shards joined by merge write what one run
// writes; an unreadable scene is an error row (exit code 4) while the rest still runs; a report is
// published whole. They run Mesa in a child process, so they belong to the Mesa suites (the
// sanitizer run checks them without leak checking, as it does every test that makes a context).
#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "io/image_io.h"
#include "report/html_report.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(PCPHONG_BINARY) + " " + args + " >" + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class MesaConform : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pcphong_conform_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// What may differ between two runs of the same cases: timings, the provenance (date, command line).
json without_timings(json results) {
  results.erase("provenance");
  for (json& c : results["cases"]) {
    c.erase("case_seconds");
  }
  return results;
}

json report_data(const fs::path& report) {
  std::string js = slurp(report / "data.js");
  js = js.substr(js.find('{'));
  js = js.substr(0, js.rfind('}') + 1);
  return without_timings(json::parse(js));
}

TEST_F(MesaConform, ShardsMergedEqualOneRun) {
  const std::string common = "conform spheres tiny --size 160x120 --models exact,plane --skip stability,trade";
  // At this size one of tiny's 671 pixels is 1 LSB off for exact: a WARNING (exit 1), in every run alike.
  const int code = run(common + " --out " + (dir_ / "all").string(), dir_ / "all.log");
  ASSERT_LE(code, 1) << slurp(dir_ / "all.log");
  ASSERT_LE(run(common + " --shard 1/2 --out " + (dir_ / "s1").string(), dir_ / "s1.log"), 1) << slurp(dir_ / "s1.log");
  ASSERT_LE(run(common + " --shard 2/2 --out " + (dir_ / "s2").string(), dir_ / "s2.log"), 1) << slurp(dir_ / "s2.log");
  // Each shard ran part of the cases, and only the first ran the jobs.
  const json s1 = json::parse(slurp(dir_ / "s1" / "results.json")), s2 = json::parse(slurp(dir_ / "s2" / "results.json"));
  const json all = json::parse(slurp(dir_ / "all" / "results.json"));
  EXPECT_EQ(s1["cases"].size() + s2["cases"].size(), all["cases"].size());
  EXPECT_GT(s2["cases"].size(), 0u);
  EXPECT_TRUE(s2["jobs"].empty());
  ASSERT_EQ(run("merge " + (dir_ / "s1").string() + " " + (dir_ / "s2").string() + " --out " + (dir_ / "merged").string(),
                dir_ / "merge.log"), code) << slurp(dir_ / "merge.log");

  const json merged = json::parse(slurp(dir_ / "merged" / "results.json"));
  EXPECT_EQ(without_timings(merged), without_timings(all));
  const std::regex time(R"( time="[0-9.]+")");
  EXPECT_EQ(std::regex_replace(slurp(dir_ / "merged" / "junit.xml"), time, ""),
            std::regex_replace(slurp(dir_ / "all" / "junit.xml"), time, ""));
  EXPECT_EQ(report_data(dir_ / "merged" / "report"), report_data(dir_ / "all" / "report"));
  EXPECT_EQ(slurp(dir_ / "merged" / "failures.csv"), slurp(dir_ / "all" / "failures.csv"));
  // Every file of the report is there and the same: images pixel for pixel (their metadata holds
  // frame times), result.json but for timings, the inspector data, tables and page byte for byte.
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "all" / "report")) {
    if (!e.is_regular_file() || e.path().filename() == "data.js") continue;
    const fs::path rel = fs::relative(e.path(), dir_ / "all" / "report"), other = dir_ / "merged" / "report" / rel;
    ASSERT_TRUE(fs::exists(other)) << rel;
    ++files;
    if (e.path().extension() == ".png") {
      int w = 0, h = 0, w2 = 0, h2 = 0;
      EXPECT_TRUE(read_rgba8(e.path().string(), w, h) == read_rgba8(other.string(), w2, h2)) << rel;
    } else if (e.path().filename() == "result.json") {
      json a = json::parse(slurp(e.path())), b = json::parse(slurp(other));
      for (json* j : {&a, &b}) j->erase("case_seconds");
      EXPECT_EQ(a, b) << rel;
    } else {
      EXPECT_TRUE(slurp(e.path()) == slurp(other)) << rel;
    }
  }
  EXPECT_GE(files, 7u * all["cases"].size());
}

TEST_F(MesaConform, AnUnreadableSceneIsAnErrorRowAndTheRestRuns) {
  const fs::path bad = dir_ / "broken.gltf";
  std::ofstream(bad) << "{ not json";
  const fs::path out = dir_ / "out";
  EXPECT_EQ(run("conform " + bad.string() + " spheres --size 160x120 --models exact --skip error-table,stability,trade --out " +
                    out.string(), dir_ / "log"), 4);
  const json r = json::parse(slurp(out / "results.json"));
  ASSERT_EQ(r["cases"].size(), 3u);  // the error row, spheres from its default camera and its scene camera
  EXPECT_EQ(r["cases"][0]["verdict"], "error");
  EXPECT_EQ(r["cases"][0]["status"], "error");
  EXPECT_NE(slurp(out / "failures.csv").find("\nbroken,-,error\n"), std::string::npos) << slurp(out / "failures.csv");
  EXPECT_NE(r["cases"][0]["error"].get<std::string>().find("broken.gltf"), std::string::npos);
  EXPECT_EQ(r["cases"][1]["verdict"], "pass");
  EXPECT_EQ(r["verdict"], "error");
  const std::string log = slurp(dir_ / "log");
  EXPECT_NE(log.find("conform: ERROR"), std::string::npos) << log;
  EXPECT_NE(slurp(out / "junit.xml").find("<error message="), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report" / "index.html"));
}

TEST_F(MesaConform, BadShardsAndPartsAreUsageErrors) {
  EXPECT_EQ(run("conform spheres --shard 3/2 --out " + (dir_ / "o").string(), dir_ / "log"), 5);
  EXPECT_NE(slurp(dir_ / "log").find("--shard"), std::string::npos);
  EXPECT_EQ(run("conform spheres --skip nothing --out " + (dir_ / "o").string(), dir_ / "log"), 5);
  EXPECT_NE(slurp(dir_ / "log").find("--skip"), std::string::npos);
  EXPECT_EQ(run("merge " + (dir_ / "missing").string() + " --out " + (dir_ / "m").string(), dir_ / "log"), 4);
  EXPECT_NE(slurp(dir_ / "log").find("results.json"), std::string::npos);
}

TEST_F(MesaConform, BenchTimesBothSidesPerThreadCount) {
  const fs::path out = dir_ / "bench.json";
  ASSERT_EQ(run("bench spheres --size 96x64 --threads 1,2 --models exact,plane --repeat 1 --json " + out.string(),
                dir_ / "log"), 0) << slurp(dir_ / "log");
  const json b = json::parse(slurp(out));
  ASSERT_EQ(b["rows"].size(), 4u);  // 2 thread counts x 2 models, spheres' one scene camera
  for (const json& r : b["rows"]) {
    EXPECT_GT(r["ratio"].get<double>(), 0.0);
    EXPECT_NEAR(r["ratio"].get<double>(), r["median_ms"].get<double>() / r["mesa"]["median_ms"].get<double>(), 1e-9);
    EXPECT_EQ(r["mesa"]["target"], "RGBA8");
    EXPECT_GT(r["shaded_pixels"].get<int>(), 0);
    // The stages' times: the vertex transform is a part of transform + clip + set-up.
    const json& st = r["stages_ms"];
    EXPECT_GT(st["transform"].get<double>(), 0.0);
    EXPECT_GE(st["clip_setup"].get<double>(), 0.0);
    EXPECT_NEAR(st["transform"].get<double>() + st["clip_setup"].get<double>(), st["transform_clip_setup"].get<double>(), 1e-9);
    EXPECT_GT(st["raster_shade"].get<double>(), 0.0);
    // Two threads' speed-up, from a one-thread frame drawn beside each frame; 1 on one thread.
    if (r["threads"] == 1) {
      EXPECT_EQ(r["speedup_over_1_thread"].get<double>(), 1.0);
      EXPECT_EQ(r["bands"], "one thread");
    } else {
      EXPECT_GT(r["speedup_over_1_thread"].get<double>(), 0.0);
      EXPECT_EQ(r["bands"], "shares");  // spheres' 19,200 triangles: more than a queued frame's 2,047
    }
  }
  EXPECT_EQ(b["rows"][0]["mesa"]["lp_num_threads"].get<int>() <= 1, true);  // one thread: the faster of 0 and 1
  EXPECT_EQ(b["rows"][2]["mesa"]["lp_num_threads"], 2);
}

TEST_F(MesaConform, ScalingSweepsPixelsAndTriangles) {
  const fs::path out = dir_ / "scaling";
  ASSERT_EQ(run("scaling --sizes 64,128 --scenes spheres --triangles 500,4000 --triangle-size 96x64 --repeat 1 --out " +
                    out.string(), dir_ / "log"), 0) << slurp(dir_ / "log");
  const json s = json::parse(slurp(out / "scaling.json"));
  ASSERT_EQ(s["rows"].size(), 4u);
  EXPECT_EQ(s["rows"][0]["sweep"], "pixels");
  EXPECT_EQ(s["rows"][1]["width"], 128);
  EXPECT_EQ(s["rows"][2]["sweep"], "triangles");
  for (int i : {2, 3}) {  // the sphere has about the triangles asked for
    const double want = i == 2 ? 500 : 4000, got = s["rows"][i]["triangles"].get<double>();
    EXPECT_NEAR(got / want, 1.0, 0.05) << got;
  }
  for (const json& r : s["rows"]) {
    EXPECT_GT(r["cpu_ms"].get<double>(), 0.0);
    EXPECT_GT(r["llvmpipe_ms"].get<double>(), 0.0);
    EXPECT_GT(r["shaded_pixels"].get<int>(), 0);
  }
  const std::string svg = slurp(out / "scaling.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("Time against triangle count"), std::string::npos);
  EXPECT_NE(slurp(out / "scaling.md").find("| triangles | sphere-4000 |"), std::string::npos);
  EXPECT_EQ(run("scaling --sizes 0 --out " + out.string(), dir_ / "log"), 5);
  EXPECT_NE(slurp(dir_ / "log").find("--sizes"), std::string::npos);
}

TEST_F(MesaConform, AReportIsPublishedWhole) {
  fs::create_directories(dir_ / "report");
  std::ofstream(dir_ / "report" / "old.txt") << "old";
  fs::create_directories(dir_ / "report.partial");
  std::ofstream(dir_ / "report.partial" / "new.txt") << "new";
  publish_directory((dir_ / "report.partial").string(), (dir_ / "report").string());
  EXPECT_TRUE(fs::exists(dir_ / "report" / "new.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "report" / "old.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "report.partial"));
  EXPECT_FALSE(fs::exists(dir_ / "report.old"));
}

}  // namespace
}  // namespace pcphong
