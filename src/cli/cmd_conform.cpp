// pcphong conform: the main job in one command — conformance of every model against live Mesa, the
// error table, the trade and the stability sweep — with a summary, one verdict and an HTML report.
// pcphong merge: the results of `conform --shard K/N` runs joined into what one run writes.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "analysis/error_table.h"
#include "analysis/stability.h"
#include "analysis/trade.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/compare_cases.h"
#include "cpu/models/tw_model.h"
#include "io/image_io.h"
#include "report/html_report.h"
#include "report/stability_report.h"
#include "report/trade_report.h"
#include "scene/gltf_io.h"

namespace pcphong::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kDefaultModels = "plane,exact,affine,quadratic,piecewise,cubic,subdiv:8,newton,minimax:3,adaptive:0.5";
const std::vector<std::string> kJobs = {"error-table", "stability", "trade"};

struct ConformArgs {
  std::vector<std::string> scenes;
  std::string out = "out/conform";
  std::string models = kDefaultModels;
  std::string size = "640x480";
  std::string cameras = "all";
  std::string shard = "1/1";
  std::vector<std::string> skip;
  int repeat = 3;
};

std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

bool skipped(const ConformArgs& a, const std::string& what) {
  return std::find(a.skip.begin(), a.skip.end(), what) != a.skip.end();
}

// A model's folder name: ':' would read as a URL scheme in the report's relative links.
std::string folder_name(std::string model) {
  std::replace(model.begin(), model.end(), ':', '_');
  return model;
}

// How conform judges each model: the plane models must equal Mesa on every pixel; exact and affine
// meet the conformance bar (compare's defaults); every approximation stays within its own bound.
CaseSettings settings_for(const std::string& model, const ConformArgs& a, const fs::path& cases_root) {
  CaseSettings s;
  s.o.size = a.size;
  s.o.camera = "scene";
  s.o.render.model = model;
  s.against = default_against(model);
  if (model.rfind("plane", 0) == 0) {
    s.t.fail = s.t.warn = s.t.hardfail = 0;
    s.t.coverpercent = 0;
  } else if (model != "exact" && model != "affine") {
    s.bounds = true;
  }
  s.out = (cases_root / folder_name(model)).string();
  s.inspector = true;
  return s;
}

struct Shard {
  int k = 1, n = 1;
  bool owns(int index) const { return index % n == k - 1; }
};

Shard parse_shard(const std::string& text) {
  Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.k, &s.n, &tail) != 2 || s.n < 1 || s.k < 1 || s.k > s.n)
    throw UsageError("--shard: '" + text + "' is not K/N with 1 <= K <= N");
  return s;
}

// On a terminal one live line (case k of n, what runs, elapsed, estimate); otherwise (CI logs) one
// line per case.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(fileno(stdout))) {}
  void begin(const std::string& what) {
    ++done_;
    if (!tty_) return;
    const double elapsed = seconds();
    const double left = done_ > 1 ? elapsed / double(done_ - 1) * double(total_ - done_ + 1) : 0.0;
    std::printf("\r\033[K[%zu/%zu] %s  %.0f s elapsed%s", done_, total_, what.c_str(), elapsed,
                done_ > 1 ? (", about " + std::to_string(int(left)) + " s left").c_str() : "");
    std::fflush(stdout);
  }
  void line(const std::string& text) {
    if (!tty_) std::printf("[%zu/%zu] %s\n", done_, total_, text.c_str());
    std::fflush(stdout);
  }
  void finish() {
    if (tty_) std::printf("\r\033[K");
  }

 private:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  std::size_t total_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct PlannedCase {
  int index;
  std::size_t scene;
  int camera;
  bool several;
  std::string model;
};

CaseReport error_case(const std::string& scene, const std::string& model, const std::string& message, int index) {
  CaseReport c;
  c.scene = c.name = scene;
  c.camera = "-";
  c.model = model;
  c.against = "-";
  c.error = message;
  c.index = index;
  return c;
}

json provenance(const std::vector<CaseReport>& cases) {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  json p = {{"machine", machine_description()}, {"date", date}, {"pcphong", PCPHONG_VERSION},
            {"git revision", PCPHONG_GIT_REVISION}, {"command line", command_line()}};
  for (const CaseReport& c : cases)
    if (c.error.empty()) {
      p["GL renderer"] = c.gl_renderer;
      p["Mesa version"] = c.mesa_version;
      break;
    }
  return p;
}

// The case JSON the report reads: case_json plus its folder.
json report_case(const CaseReport& c) {
  json j = case_json(c);
  j["dir"] = "cases/" + folder_name(c.model) + "/" + c.name;
  return j;
}

// The verdict over cases and jobs: an error anywhere wins, then failure, warning, pass.
struct Overall {
  std::string verdict, line;
  int exit_code = kExitPass;
};

Overall overall(const json& cases, const json& jobs) {
  std::map<std::string, int> n;
  std::vector<std::string> errors;
  for (const json& c : cases) {
    ++n[c["verdict"].get<std::string>()];
    if (c["verdict"] == "error") errors.push_back(c["scene"].get<std::string>() + ": " + c["error"].get<std::string>());
  }
  for (const auto& [name, j] : jobs.items()) {
    const std::string s = j["status"];
    if (s.rfind("error", 0) == 0) errors.push_back(name + ": " + s);
    if (s == "failure") ++n["failure"];
  }
  Overall o;
  o.verdict = !errors.empty() ? "error" : n["failure"] ? "failure" : n["warning"] ? "warning" : "pass";
  o.exit_code = !errors.empty() ? kExitFileError : n["failure"] ? kExitFailure : n["warning"] ? kExitWarning : kExitPass;
  std::string v = o.verdict;
  for (char& ch : v) ch = char(std::toupper(ch));
  o.line = v + ": " + std::to_string(cases.size()) + " cases, " + std::to_string(n["pass"]) + " passed, " +
           std::to_string(n["warning"]) + " warnings, " + std::to_string(n["failure"]) + " failures, " +
           std::to_string(errors.size()) + " errors";
  for (const std::string& e : errors) o.line += "; " + e;
  return o;
}

// The pixel the report's self-test inspects: the worst pixel of the case with the largest error.
json selftest_pixel(const json& cases) {
  const json* best = nullptr;
  for (const json& c : cases)
    if (c["verdict"] != "error" && c["max_error_lsb"].get<double>() > 0 &&
        (!best || c["max_error_lsb"].get<double>() > (*best)["max_error_lsb"].get<double>()))
      best = &c;
  if (!best) return nullptr;
  const json& w = (*best)["worst_pixel"];
  return {{"index", (*best)["index"]}, {"x", w["x"]}, {"y", w["y"]}, {"mesa", w["mesa"]}, {"cpu", w["cpu"]},
          {"err", (*best)["max_error_lsb"].get<int>()}};
}

// results.json, junit.xml, the report (published whole) and the printed summary.
int finish(const fs::path& out, const fs::path& partial, json cases, const json& jobs, const json& prov, Shard shard) {
  std::sort(cases.begin(), cases.end(), [](const json& a, const json& b) { return a["index"] < b["index"]; });
  const Overall o = overall(cases, jobs);
  json results = {{"provenance", prov}, {"shard", {{"k", shard.k}, {"n", shard.n}}}, {"cases", cases}, {"jobs", jobs},
                  {"verdict", o.verdict}, {"verdict_line", o.line}, {"selftest", selftest_pixel(cases)}};
  write_text_file((out / "results.json").string(), results.dump(1) + "\n");
  write_text_file((out / "junit.xml").string(), junit_xml(cases));
  write_html_report(partial.string(), results);
  publish_directory(partial.string(), (out / "report").string());

  // The summary: one row per model, one per job, the verdict.
  std::map<std::string, std::array<double, 7>> rows;  // cases pass warn fail error min-identical max-lsb
  std::vector<std::string> order;
  for (const json& c : cases) {
    const std::string m = c["model"];
    if (!rows.count(m)) { rows[m] = {0, 0, 0, 0, 0, 100, 0}; order.push_back(m); }
    auto& r = rows[m];
    const std::string v = c["verdict"];
    r[0] += 1;
    r[v == "pass" ? 1 : v == "warning" ? 2 : v == "failure" ? 3 : 4] += 1;
    if (v != "error") {
      r[5] = std::min(r[5], c["identical_percent"].get<double>());
      r[6] = std::max(r[6], c["max_error_lsb"].get<double>());
    }
  }
  std::printf("%-14s %6s %6s %6s %6s %6s %12s %8s\n", "model", "cases", "pass", "warn", "fail", "error", "identical %",
              "max LSB");
  for (const std::string& m : order) {
    const auto& r = rows[m];
    std::printf("%-14s %6.0f %6.0f %6.0f %6.0f %6.0f %12.3f %8.0f\n", m.c_str(), r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
  }
  for (const auto& [name, j] : jobs.items()) std::printf("%-14s %s\n", name.c_str(), j["status"].get<std::string>().c_str());
  std::printf("conform: %s\nreport: %s\n", o.line.c_str(), (out / "report" / "index.html").string().c_str());
  return o.exit_code;
}

// A job that throws is an error row of its own; the run goes on.
json run_job(const std::function<json()>& job) {
  try {
    return job();
  } catch (const std::exception& e) {
    return {{"status", std::string("error: ") + e.what()}};
  }
}

int run_conform(const ConformArgs& a) {
  const Shard shard = parse_shard(a.shard);
  const std::vector<std::string> models = split(a.models);
  for (const std::string& m : models) check_model(m);
  parse_size(a.size);
  for (const std::string& s : a.skip)
    if (s != "conformance" && std::find(kJobs.begin(), kJobs.end(), s) == kJobs.end())
      throw UsageError("--skip: unknown part '" + s + "' (conformance, error-table, stability, trade)");
  // One llvmpipe thread throughout: the trade needs it (same thread count as the CPU renderer),
  // and Mesa's output does not depend on it (MESA.md).
  setenv("LP_NUM_THREADS", "1", 1);
  const std::vector<SceneSource> sources = resolve_scenes(a.scenes.empty() ? std::vector<std::string>{"builtin"} : a.scenes);
  const fs::path out = a.out, partial = out / "report.partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "cases");

  // The full, deterministic case list; this shard takes every N-th case.
  std::vector<std::optional<Scene>> scenes;
  std::vector<CaseReport> cases;
  std::vector<PlannedCase> plan;
  int index = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    try {
      scenes.emplace_back(load_scene(sources[i]));
    } catch (const std::exception& e) {
      scenes.emplace_back();
      std::cerr << "pcphong: " << e.what() << "\n";
      if (shard.owns(index)) cases.push_back(error_case(sources[i].name, "-", e.what(), index));
      ++index;
      continue;
    }
    print_warnings(*scenes.back());
    const std::vector<int> cams = cameras_to_compare(a.cameras, *scenes.back());
    if (skipped(a, "conformance")) continue;
    for (const std::string& m : models)
      for (int cam : cams) plan.push_back({index++, i, cam, cams.size() > 1, m});
  }
  std::erase_if(plan, [&](const PlannedCase& p) { return !shard.owns(p.index); });
  std::vector<std::string> jobs_here;
  if (shard.k == 1)
    for (const std::string& j : kJobs)
      if (!skipped(a, j)) jobs_here.push_back(j);

  const auto cpu = make_renderer("cpu"), mesa = make_renderer("mesa");
  Progress progress(plan.size() + jobs_here.size());
  for (const PlannedCase& p : plan) {
    const std::string& scene_name = sources[p.scene].name;
    progress.begin(scene_name + " " + p.model);
    CaseReport c;
    try {
      c = compare_case(*scenes[p.scene], scene_name, p.camera, p.several, settings_for(p.model, a, partial / "cases"),
                       *cpu, *mesa);
    } catch (const std::exception& e) {
      c = error_case(scene_name, p.model, e.what(), p.index);
    }
    c.index = p.index;
    cases.push_back(c);
    progress.line(case_line(c));
  }

  json jobs = json::object();
  for (const std::string& name : jobs_here) {
    progress.begin(name);
    if (name == "error-table") {
      jobs["error table"] = run_job([&] {
        const std::string md = error_table_markdown({0.5, 1.5, 2, 3, 4, 5, 10, 30, 100},
                                                    split("affine,quadratic,piecewise,cubic,minimax:2,minimax:3,minimax:4,subdiv:8,newton"), 257);
        write_text_file((partial / "error-table.md").string(), md);
        return json{{"status", "done"}, {"md", md}};
      });
    } else if (name == "stability") {
      jobs["stability"] = run_job([&] {
        std::string md = stability_markdown_header();
        json all = json::array();
        bool pass = true;
        for (const StabilityCase& c : stability_cases()) {
          const StabilityResult r = run_stability_case(c, *cpu, *mesa);
          md += stability_markdown_row(r);
          all.push_back(stability_json(c, r));
          pass = pass && r.pass;
        }
        fs::create_directories(partial / "stability");
        write_text_file((partial / "stability" / "stability.md").string(), md);
        write_text_file((partial / "stability" / "stability.json").string(), all.dump(1) + "\n");
        return json{{"status", pass ? "pass" : "failure"}, {"md", md}};
      });
    } else {
      jobs["trade"] = run_job([&] {
        TradeOptions opt;
        opt.models = models;
        if (std::find(opt.models.begin(), opt.models.end(), "exact") == opt.models.end()) opt.models.insert(opt.models.begin(), "exact");
        opt.size = parse_size(a.size);
        opt.repeat = a.repeat;
        opt.both_edge_modes = false;
        std::vector<TradeRow> rows;
        for (std::size_t i = 0; i < sources.size(); ++i) {
          if (!scenes[i]) continue;
          const View view = make_view(*scenes[i], scenes[i]->cameras.empty() ? kDefaultCamera : 0, opt.size);
          const std::vector<TradeRow> r = measure_trade(*scenes[i], sources[i].name, view, opt, *cpu, *mesa);
          rows.insert(rows.end(), r.begin(), r.end());
        }
        const std::string header = "Measured on " + machine_description() + "; " + std::to_string(opt.repeat) +
                                   " timed repeats after one warm-up, one thread for the CPU and for llvmpipe.";
        const fs::path dir = partial / "trade";
        fs::create_directories(dir);
        const std::string md = trade_markdown(rows, header);
        write_text_file((dir / "trade.md").string(), md);
        write_text_file((dir / "trade.csv").string(), trade_csv(rows));
        write_text_file((dir / "trade.json").string(), trade_json(rows, header));
        write_text_file((dir / "trade.svg").string(), trade_svg(rows));
        return json{{"status", "done"}, {"md", md}, {"svg", "trade/trade.svg"},
                    {"rows", json::parse(trade_json(rows, header))["rows"]}};
      });
    }
    progress.line(name + ": " + jobs.back()["status"].get<std::string>());
  }
  progress.finish();

  json case_list = json::array();
  for (const CaseReport& c : cases) case_list.push_back(report_case(c));
  return finish(out, partial, case_list, jobs, provenance(cases), shard);
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int run_merge(const MergeArgs& a) {
  const fs::path out = a.out, partial = out / "report.partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "cases");
  json cases = json::array(), jobs = json::object(), prov;
  std::set<int> shards_seen;
  int n = 0;
  for (const std::string& dir : a.dirs) {
    const std::string path = (fs::path(dir) / "results.json").string();
    json r;
    try {
      r = json::parse(read_text_file(path));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": not a conform results file (" + e.what() + ")");
    }
    const int k = r["shard"]["k"], shards = r["shard"]["n"];
    if (n && shards != n) throw UsageError(path + ": shard of " + std::to_string(shards) + ", the others of " + std::to_string(n));
    n = shards;
    if (!shards_seen.insert(k).second) throw UsageError(path + ": shard " + std::to_string(k) + " given twice");
    for (const json& c : r["cases"]) cases.push_back(c);
    for (const auto& [name, j] : r["jobs"].items()) jobs[name] = j;
    if (k == 1) prov = r["provenance"];
    if (fs::exists(fs::path(dir) / "report"))
      fs::copy(fs::path(dir) / "report", partial, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  if (int(shards_seen.size()) != n) throw UsageError("merge: " + std::to_string(shards_seen.size()) + " of " + std::to_string(n) + " shards given");
  for (const char* f : {"index.html", "report.js", "report.css", "data.js"}) fs::remove(partial / f);
  return finish(out, partial, cases, jobs, prov, Shard{1, 1});
}

}  // namespace

void register_conform(CLI::App& app, Action& run) {
  auto a = std::make_shared<ConformArgs>();
  CLI::App* cmd = app.add_subcommand(
      "conform", "The main job: every model against live Mesa, the error table, the trade and the stability sweep; "
                 "a summary, one verdict and an HTML report (DIR/report/index.html)");
  cmd->footer("Exit codes: 0 pass, 1 warning, 2 failure, 4 a scene, file or GL error (the rest still runs), 5 usage error.");
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin' (the default), .gltf/.glb files or directories");
  cmd->add_option("--out", a->out, "Directory for results.json, junit.xml and report/")->capture_default_str();
  cmd->add_option("--models", a->models, "Comma-separated models")->capture_default_str();
  cmd->add_option("--size", a->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--cameras", a->cameras, "all (default camera and every scene camera) | scene | default | N")->capture_default_str();
  cmd->add_option("--shard", a->shard, "K/N: run every N-th case from the K-th (jobs run on shard 1); join with merge")
      ->capture_default_str();
  cmd->add_option("--skip", a->skip, "Parts to leave out: conformance, error-table, stability, trade")->delimiter(',');
  cmd->add_option("--repeat", a->repeat, "Timed renders per model in the trade")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->callback([&run, a] { run = [a] { return run_conform(*a); }; });

  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("merge", "Join the results and reports of conform --shard K/N runs into one");
  merge->add_option("DIR", m->dirs, "The shards' --out directories")->required();
  merge->add_option("--out", m->out, "Directory for the merged results.json, junit.xml and report/")->required();
  merge->callback([&run, m] { run = [m] { return run_merge(*m); }; });
}

}  // namespace pcphong::cli
