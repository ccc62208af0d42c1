// pcphong conform: the main job in one command — conformance of every model against live Mesa, the
// error table, the trade and the stability sweep — with a summary, one verdict and an HTML report.
// pcphong merge: the results of `conform --shard K/N` runs joined into what one run writes.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <map>
#include <cstdio>
#include <filesystem>
#include <iostream>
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
#include "cli/conform_results.h"
#include "cli/isolated_renderer.h"
#include "cli/journal.h"
#include "cli/renderer_registry.h"
#include "cli/run_status.h"
#include "cpu/cpu_renderer.h"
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

constexpr const char* kDefaultModels = "plane,gouraud,exact,affine,quadratic,piecewise,cubic,subdiv:8,newton,minimax:3,adaptive:0.5";
const std::vector<std::string> kJobs = {"error-table", "stability", "trade"};

struct ConformArgs {
  std::vector<std::string> scenes;
  std::string out = "out/conform";
  std::string models = kDefaultModels;
  std::string size = "640x480";
  CameraChoice camera{"all"};
  std::string shard = "1/1";
  std::vector<std::string> skip;
  int repeat = 3;
  std::string renderer = "cpu";
  std::vector<std::string> renderer_options;
  IsolationFlags isolation;
  std::string expectations, flakes, skips;  // baselines (cli/run_status.h)
  int retry_unexpected = 0;
  std::string resume;  // --resume DIR
};

bool skipped(const ConformArgs& a, const std::string& what) {
  return std::find(a.skip.begin(), a.skip.end(), what) != a.skip.end();
}

// How conform judges each model: the plane models, and gouraud against its Mesa twin, must equal
// Mesa on every pixel (gouraud's error against Mesa smooth is the trade's to show); exact and affine
// meet the conformance bar (compare's defaults); every approximation stays within its own bound.
// A plug-in is judged as exact is, against Mesa smooth.
CaseSettings settings_for(const std::string& model, const ConformArgs& a, const fs::path& cases_root) {
  CaseSettings s;
  s.o.size = a.size;
  s.o.camera = a.camera;
  s.o.render.renderer_options = a.renderer_options;
  s.out = (cases_root / folder_name(model)).string();
  s.inspector = true;
  if (!is_builtin_cpu(a.renderer)) {
    s.against = "smooth";
    return s;
  }
  s.o.render.model = model;
  s.against = default_against(model);
  if (model.rfind("plane", 0) == 0 || s.against == "gouraud") {
    s.t.fail = s.t.warn = s.t.hardfail = 0;
    s.t.coverpercent = 0;
  } else if (model != "exact" && model != "affine") {
    s.bounds = true;
  }
  return s;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.k, &s.n, &tail) != 2 || s.n < 1 || s.k < 1 || s.k > s.n)
    throw UsageError("--shard: '" + text + "' is not K/N with 1 <= K <= N");
  return s;
}

// On a terminal one live line (case k of n, what runs, the unexpected results so far, elapsed,
// estimate), and each unexpected result as a line of its own as it happens; otherwise (CI logs)
// one line per case.
class Progress {
 public:
  // `already`: the cases and jobs a resumed run found done.
  Progress(std::size_t total, std::size_t already) : total_(total), done_(already), tty_(isatty(fileno(stdout))) {}
  void begin(const std::string& what) {
    ++done_;
    if (!tty_) return;
    const double elapsed = seconds();
    const double left = done_ > 1 ? elapsed / double(done_ - 1) * double(total_ - done_ + 1) : 0.0;
    std::printf("\r\033[K[%zu/%zu] %s%s  %.0f s elapsed%s", done_, total_, what.c_str(),
                unexpected_ ? ("  " + std::to_string(unexpected_) + " unexpected").c_str() : "", elapsed,
                done_ > 1 ? (", about " + std::to_string(int(left)) + " s left").c_str() : "");
    std::fflush(stdout);
  }
  void line(const std::string& text, bool unexpected = false) {
    unexpected_ += unexpected;
    if (!tty_) std::printf("[%zu/%zu] %s\n", done_, total_, text.c_str());
    else if (unexpected) std::printf("\r\033[K%s\n", text.c_str());
    std::fflush(stdout);
  }
  void finish() {
    if (tty_) std::printf("\r\033[K");
  }

 private:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  std::size_t total_, done_, unexpected_ = 0;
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

// A case with its runner status: the first try's (raw), what the baselines make of it, and the
// statuses and lines of its retries.
struct ConformCase {
  CaseReport report;
  Status raw = Status::Pass, status = Status::Pass;
  json tries = json::array();
};

Status raw_status(const CaseReport& c) {
  return !c.failure.empty() ? *parse_status(c.failure) : status_of_verdict(case_status(c));
}

// The case's name before it runs (compare_case names it so).
std::string planned_name(const PlannedCase& p, const std::string& scene_name) {
  return p.several ? scene_name + "@" + camera_label(p.camera) : scene_name;
}

// One try of a planned case: its images in `cases_root`; a renderer's failure is the case's status.
CaseReport try_case(const PlannedCase& p, const Scene& scene, const std::string& scene_name, const ConformArgs& a,
                    const fs::path& cases_root, Renderer& cpu, Renderer& mesa) {
  CaseReport c;
  const CaseSettings settings = settings_for_scene(settings_for(p.model, a, cases_root), scene, is_builtin_cpu(a.renderer));
  auto failed = [&](const std::string& message) {
    c = error_case(scene_name, p.model, message, p.index);
    c.name = planned_name(p, scene_name);
    c.camera = camera_label(p.camera);
    c.against = settings.against;
  };
  try {
    static CaseFrames frames;  // one run at a time; reused from case to case
    c = compare_case(scene, scene_name, p.camera, p.several, settings, cpu, mesa, &frames);
  } catch (const WorkerFailure& e) {
    failed(e.what());
    c.failure = status_name(e.kind);
  } catch (const std::exception& e) {
    failed(e.what());
  }
  c.index = p.index;
  return c;
}

// Runs a case, judges it by the baseline, and retries an unexpected status in fresh workers: a
// status that changes between tries is a flake (deqp-runner, wptrunner --retry-unexpected).
ConformCase run_case(const PlannedCase& p, const Scene& scene, const std::string& scene_name, const ConformArgs& a,
                     const Baseline& baseline, const fs::path& cases_root, Renderer& cpu, Renderer& mesa) {
  ConformCase k;
  const std::string name = planned_name(p, scene_name);
  if (baseline.skipped(name, p.model)) {
    k.report = error_case(scene_name, p.model, "skipped (--skips)", p.index);
    k.report.name = name;
    k.raw = k.status = Status::Skip;
    return k;
  }
  k.report = try_case(p, scene, scene_name, a, cases_root, cpu, mesa);
  k.raw = raw_status(k.report);
  k.status = baseline.judge(k.raw, name, p.model);
  for (int t = 1; t <= a.retry_unexpected && !is_success(k.status); ++t) {
    restart_worker(cpu);
    restart_worker(mesa);
    const CaseReport again = try_case(p, scene, scene_name, a, cases_root / "retries" / std::to_string(t), cpu, mesa);
    const Status s = raw_status(again);
    k.tries.push_back({{"status", status_name(s)}, {"line", case_line(again)}});
    if (s != k.raw) k.status = Status::Flake;
  }
  return k;
}

// A job that throws is an error row of its own; the run goes on.
json run_job(const std::function<json()>& job) {
  try {
    return job();
  } catch (const std::exception& e) {
    return {{"status", std::string("error: ") + e.what()}};
  }
}

// The run's shared state, for the jobs.
struct JobContext {
  const ConformArgs& a;
  const std::vector<SceneSource>& sources;
  const std::vector<std::optional<Scene>>& scenes;
  const std::vector<std::string>& models;
  bool builtin;
  Renderer& job_renderer;
  Renderer& mesa;
  const fs::path& partial;
};

// One of kJobs: its key in results.json's "jobs" and its result.
std::pair<std::string, json> run_named_job(const std::string& name, const JobContext& x) {
  const ConformArgs& a = x.a;
  const fs::path& partial = x.partial;
  if (name == "error-table") {
    return {"error table", run_job([&] {
      const std::string md = error_table_markdown({0.5, 1.5, 2, 3, 4, 5, 10, 30, 100},
                                                  split_list("affine,quadratic,piecewise,cubic,minimax:2,minimax:3,minimax:4,subdiv:8,newton"), 257);
      write_text_file((partial / "error-table.md").string(), md);
      return json{{"status", "done"}, {"md", md}};
    })};
  } else if (name == "stability") {
    return {"stability", run_job([&] {
      std::string md = stability_markdown_header();
      json all = json::array();
      bool pass = true;
      for (const StabilityCase& c : stability_cases()) {
        const StabilityResult r = run_stability_case(c, x.job_renderer, x.mesa);
        md += stability_markdown_row(r);
        all.push_back(stability_json(c, r));
        pass = pass && r.pass;
      }
      fs::create_directories(partial / "stability");
      write_text_file((partial / "stability" / "stability.md").string(), md);
      write_text_file((partial / "stability" / "stability.json").string(), all.dump(1) + "\n");
      return json{{"status", pass ? "pass" : "failure"}, {"md", md}};
    })};
  } else {
    return {"trade", run_job([&] {
      TradeOptions opt;
      opt.models = x.models;
      if (x.builtin && std::find(opt.models.begin(), opt.models.end(), "exact") == opt.models.end())
        opt.models.insert(opt.models.begin(), "exact");
      opt.renderer_options = a.renderer_options;
      opt.size = parse_size(a.size);
      opt.repeat = a.repeat;
      opt.both_edge_modes = false;
      std::vector<TradeRow> rows;
      for (std::size_t i = 0; i < x.sources.size(); ++i) {
        const std::optional<Scene>& scene = x.scenes[i];
        if (!scene) continue;
        const View view = make_view(*scene, scene->cameras.empty() ? kDefaultCamera : 0, opt.size);
        const std::vector<TradeRow> r = measure_trade(*scene, x.sources[i].name, view, opt, x.job_renderer, x.mesa);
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
      const json parsed = json::parse(trade_json(rows, header));
      return json{{"status", "done"}, {"md", md}, {"svg", "trade/trade.svg"}, {"rows", parsed["rows"]},
                  {"requirements", parsed["requirements"]}};
    })};
  }
}

// SIGINT: the case under way finishes, then conform writes what it has (a second Ctrl-C kills).
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

json args_json(const ConformArgs& a) {
  return {{"scenes", a.scenes}, {"out", a.out}, {"models", a.models}, {"size", a.size},
          {"camera", a.camera.spec}, {"camera_aspect", a.camera.aspect}, {"shard", a.shard}, {"skip", a.skip},
          {"repeat", a.repeat}, {"renderer", a.renderer}, {"renderer_options", a.renderer_options},
          {"isolate", a.isolation.isolate}, {"no_isolate", a.isolation.no_isolate},
          {"timeout", a.isolation.timeout_seconds}, {"memory_limit", a.isolation.memory_limit_bytes},
          {"expectations", a.expectations}, {"flakes", a.flakes}, {"skips", a.skips},
          {"retry_unexpected", a.retry_unexpected}};
}

ConformArgs args_from(const json& j) {
  ConformArgs a;
  a.scenes = j.at("scenes").get<std::vector<std::string>>();
  a.out = j.at("out"), a.models = j.at("models"), a.size = j.at("size");
  a.camera.spec = j.at("camera"), a.camera.aspect = j.at("camera_aspect");
  a.shard = j.at("shard"), a.skip = j.at("skip").get<std::vector<std::string>>(), a.repeat = j.at("repeat");
  a.renderer = j.at("renderer"), a.renderer_options = j.at("renderer_options").get<std::vector<std::string>>();
  a.isolation.isolate = j.at("isolate"), a.isolation.no_isolate = j.at("no_isolate");
  a.isolation.timeout_seconds = j.at("timeout"), a.isolation.memory_limit_bytes = j.at("memory_limit");
  a.expectations = j.at("expectations"), a.flakes = j.at("flakes"), a.skips = j.at("skips");
  a.retry_unexpected = j.at("retry_unexpected");
  return a;
}

// A finished case as results.json holds it: its report, its runner status, its tries.
json case_record(const ConformCase& k) {
  json j = report_case(k.report);
  j["status"] = status_name(k.status);
  j["first_status"] = status_name(k.raw);
  if (!k.tries.empty()) j["tries"] = k.tries;
  return j;
}

// The planned cases' identity, which a resumed run must find unchanged.
json plan_json(const std::vector<PlannedCase>& plan, const std::vector<SceneSource>& sources) {
  json j = json::array();
  for (const PlannedCase& p : plan) j.push_back({p.index, planned_name(p, sources[p.scene].name), p.model});
  return j;
}

// DIR/failures.csv from results.json's cases, in the cases' order.
void write_failures_csv(const fs::path& out, json cases) {
  std::sort(cases.begin(), cases.end(), [](const json& a, const json& b) { return a["index"] < b["index"]; });
  std::vector<CaseOutcome> outcomes;
  for (const json& c : cases) {
    const Status s = case_status_of(c);
    const auto first = c.contains("first_status") ? parse_status(c["first_status"].get<std::string>()) : std::nullopt;
    outcomes.push_back({c.value("case", ""), c.value("model", ""), first.value_or(s), s});
  }
  write_text_file((out / "failures.csv").string(), failures_csv(outcomes));
}

// The full, deterministic case list, of which this shard takes every N-th case (Shard::owns), and
// the scenes they draw; a scene that cannot be read is one error case.
struct CasePlan {
  std::vector<std::optional<Scene>> scenes;  // one a source; empty where it could not be read
  std::vector<CaseReport> unreadable;
  std::vector<PlannedCase> cases;
};

CasePlan plan_cases(const ConformArgs& a, const std::vector<SceneSource>& sources, const std::vector<std::string>& models,
                    const Shard& shard) {
  CasePlan out;
  int index = 0;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    try {
      out.scenes.emplace_back(load_scene(sources[i]));
    } catch (const std::exception& e) {
      out.scenes.emplace_back();
      std::cerr << "pcphong: " << e.what() << "\n";
      if (shard.owns(index)) out.unreadable.push_back(error_case(sources[i].name, "-", e.what(), index));
      ++index;
      continue;
    }
    print_warnings(*out.scenes.back());
    const std::vector<int> cams = resolve_cameras(a.camera, *out.scenes.back(), sources[i].name);
    if (skipped(a, "conformance")) continue;
    for (const std::string& m : models)
      for (int cam : cams) out.cases.push_back({index++, i, cam, cams.size() > 1, m});
  }
  std::erase_if(out.cases, [&](const PlannedCase& p) { return !shard.owns(p.index); });
  return out;
}

// What a run has recorded: its finished cases and jobs, its provenance and its journal.
struct RunRecord {
  std::map<int, json> done;
  json jobs = json::object(), provenance;
  Journal journal;
};

// A new run's record (an empty report folder and a new journal), or a resumed one's: the journal's
// finished cases, their images and its provenance, where its plan is still this one.
RunRecord open_run(const ConformArgs& a, const json* resumed_header, const std::vector<PlannedCase>& plan,
                   const std::vector<SceneSource>& sources, std::size_t jobs_here) {
  const fs::path out = a.out, partial = out / "report.partial", journal_path = out / "journal.jsonl";
  RunRecord r;
  if (!resumed_header) {
    fs::remove_all(partial);
    fs::create_directories(partial / "cases");
    r.provenance = provenance();
    r.journal = Journal::begin(journal_path, {{"conform_journal", 1}, {"args", args_json(a)},
                                              {"cwd", fs::current_path().string()}, {"plan", plan_json(plan, sources)},
                                              {"provenance", r.provenance}});
    return r;
  }
  if ((*resumed_header)["plan"] != plan_json(plan, sources))
    throw UsageError(journal_path.string() + ": the scenes or models no longer give the cases this run planned");
  std::vector<json> entries;
  json header;
  r.journal = Journal::resume(journal_path, header, entries);
  for (const json& e : entries) {
    if (e.contains("case")) r.done[e["case"]["index"].get<int>()] = e["case"];
    if (e.contains("job")) r.jobs[e["job"].get<std::string>()] = e["result"];
  }
  r.provenance = header["provenance"];
  if (!fs::exists(partial) && fs::exists(out / "report")) fs::rename(out / "report", partial);
  fs::create_directories(partial / "cases");
  std::printf("conform: resuming %s: %zu of %zu cases and %zu of %zu jobs done\n", out.string().c_str(), r.done.size(),
              plan.size(), r.jobs.size(), jobs_here);
  return r;
}

// The report's cases: the unreadable scenes' error cases, then the run's, in plan order.
json case_list_of(const std::vector<CaseReport>& unreadable, const std::map<int, json>& done) {
  json list = json::array();
  for (const CaseReport& c : unreadable) {
    json j = report_case(c);
    j["status"] = "error";
    list.push_back(j);
  }
  for (const auto& [i, j] : done) list.push_back(j);
  return list;
}

int run_conform(const ConformArgs& a, const json* resumed_header = nullptr) {
  const Shard shard = parse_shard(a.shard);
  // One llvmpipe thread throughout: the trade needs it (same thread count as the CPU renderer),
  // and Mesa's output does not depend on it (MESA.md).
  setenv("LP_NUM_THREADS", "1", 1);
  const bool builtin = is_builtin_cpu(a.renderer);
  // The renderer held against Mesa through the plug-in ABI (the built-in one too); the jobs use
  // the built-in renderer's C++ face for its span statistics.
  const std::unique_ptr<Renderer> cpu = open_renderer(a.renderer, a.isolation), mesa = open_renderer("mesa", a.isolation);
  const std::unique_ptr<Renderer> cpu_direct = builtin ? make_cpu_renderer() : nullptr;
  Renderer& job_renderer = builtin ? *cpu_direct : *cpu;
  const std::vector<std::string> models = builtin ? split_list(a.models) : std::vector<std::string>{cpu->name()};
  if (builtin)
    for (const std::string& m : models) check_model(m);
  parse_size(a.size);
  for (const std::string& s : a.skip)
    if (s != "conformance" && std::find(kJobs.begin(), kJobs.end(), s) == kJobs.end())
      throw UsageError("--skip: unknown part '" + s + "' (conformance, error-table, stability, trade)");
  const std::vector<SceneSource> sources = resolve_scenes(a.scenes.empty() ? std::vector<std::string>{"builtin"} : a.scenes);
  const fs::path out = a.out, partial = out / "report.partial";

  Baseline baseline;
  if (!a.expectations.empty()) baseline.read_expectations(a.expectations);
  if (!a.flakes.empty()) baseline.read_flakes(a.flakes);
  if (!a.skips.empty()) baseline.read_skips(a.skips);

  const CasePlan planned = plan_cases(a, sources, models, shard);
  const std::vector<std::optional<Scene>>& scenes = planned.scenes;
  const std::vector<PlannedCase>& plan = planned.cases;
  std::vector<std::string> jobs_here;
  // The error table and the stability sweep are of pcphong's own models: a plug-in gets the trade.
  if (shard.k == 1)
    for (const std::string& j : kJobs)
      if (!skipped(a, j) && (builtin || j == "trade")) jobs_here.push_back(j);

  // Nothing is written before the command line has been checked against every scene (--camera).
  RunRecord record = open_run(a, resumed_header, plan, sources, jobs_here.size());
  std::map<int, json>& done = record.done;
  json &jobs = record.jobs, &prov = record.provenance;
  Journal& journal = record.journal;

  struct sigaction action {}, previous {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;  // the second Ctrl-C is the default: it kills
  sigaction(SIGINT, &action, &previous);
  g_interrupted = 0;
  Progress progress(plan.size() + jobs_here.size(), done.size() + jobs.size());
  std::size_t ran = done.size();
  for (const PlannedCase& p : plan) {
    if (done.count(p.index) || g_interrupted) continue;
    const std::string& scene_name = sources[p.scene].name;
    progress.begin(scene_name + " " + p.model);
    ConformCase k = run_case(p, *scenes[p.scene], scene_name, a, baseline, partial / "cases", *cpu, *mesa);
    progress.line(case_line(k.report) + (k.status != Status::Pass ? std::string(" [") + status_name(k.status) + "]" : ""),
                  !is_success(k.status));
    done[p.index] = case_record(k);
    journal.append({{"case", done[p.index]}});
    ++ran;
  }
  const JobContext context{a, sources, scenes, models, builtin, job_renderer, *mesa, partial};
  for (const std::string& name : jobs_here) {
    if (g_interrupted) break;
    const std::string key = name == "error-table" ? "error table" : name;
    if (jobs.contains(key)) continue;
    progress.begin(name);
    jobs[key] = run_named_job(name, context).second;
    journal.append({{"job", key}, {"result", jobs[key]}});
    progress.line(name + ": " + jobs[key]["status"].get<std::string>());
  }
  progress.finish();
  sigaction(SIGINT, &previous, nullptr);

  json case_list = case_list_of(planned.unreadable, done);
  add_gl_provenance(prov, case_list);
  write_failures_csv(out, case_list);
  const int code = finish(out, partial, case_list, jobs, prov, shard, {g_interrupted != 0, ran, plan.size()});
  if (g_interrupted) {
    std::printf("conform: to run the rest: pcphong conform --resume %s\n", out.string().c_str());
    return kExitInterrupted;
  }
  return code;
}

// `conform --resume DIR`: the run's settings from its journal, in the folder it was started from.
int resume_conform(const std::string& dir) {
  const fs::path out = fs::absolute(dir), journal_path = out / "journal.jsonl";
  std::vector<json> entries;
  json header;
  { Journal::resume(journal_path, header, entries); }  // checks the journal before anything runs
  ConformArgs a = args_from(header.at("args"));
  // Relative scene and baseline paths mean what they meant when the run began.
  fs::current_path(header.at("cwd").get<std::string>());
  a.out = out.string();
  return run_conform(a, &header);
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
  write_failures_csv(out, cases);  // as one unsharded run writes it
  return finish(out, partial, cases, jobs, prov, Shard{1, 1});
}

}  // namespace

void register_conform(CLI::App& app, Action& run) {
  auto a = std::make_shared<ConformArgs>();
  CLI::App* cmd = app.add_subcommand(
      "conform", "The main job: every model against live Mesa, the error table, the trade and the stability sweep; "
                 "a summary, one verdict and an HTML report (DIR/report/index.html)");
  set_footer(*cmd, "Exit codes: the most severe status's: 0 pass (and skip, expected-fail, known-flake, flake), 1 warn, 2 fail, "
             "4 error (a scene, file or GL error; the rest still runs), 5 usage error, 6 crash, 7 timeout, 8 resource, "
             "9 unexpected-pass, 130 interrupted (Ctrl-C: what ran is written; --resume DIR runs the rest).",
             {"pcphong conform builtin --out out/conform   # then open out/conform/report/index.html",
              "pcphong conform builtin --renderer ./mine.so --expectations failures.csv --out today   # then: --resume today",
              "pcphong conform builtin --shard 2/4 --out shard-2   # then: pcphong merge shard-* --out all"});
  cmd->add_option("SCENE", a->scenes, "Built-in names, 'builtin' (the default), .gltf/.glb files or directories");
  cmd->add_option("--out", a->out, "Directory for results.json, junit.xml and report/")->capture_default_str();
  cmd->add_option("--models", a->models, "Comma-separated models")->capture_default_str();
  cmd->add_option("--size", a->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  add_camera_options(*cmd, a->camera, false);
  cmd->add_option("--shard", a->shard, "K/N: run every N-th case from the K-th (jobs run on shard 1); join with merge")
      ->capture_default_str();
  cmd->add_option("--skip", a->skip, "Parts to leave out: conformance, error-table, stability, trade")->delimiter(',');
  cmd->add_option("--repeat", a->repeat, "Timed renders per model in the trade")->capture_default_str()->check(whole_number(1, 1000));
  add_renderer_options(*cmd, a->renderer, a->renderer_options, a->isolation);
  cmd->add_option("--expectations", a->expectations,
                  "CSV of known results, 'case,model,status' with # comments (a run writes DIR/failures.csv)")
      ->check(CLI::ExistingFile)->group("Baselines");
  cmd->add_option("--flakes", a->flakes, "Regexes (one a line) over 'case,model': a failure there is known-flake")
      ->check(CLI::ExistingFile)->group("Baselines");
  cmd->add_option("--skips", a->skips, "Regexes (one a line) over 'case,model': cases not run (skip)")
      ->check(CLI::ExistingFile)->group("Baselines");
  cmd->add_option("--retry-unexpected", a->retry_unexpected,
                  "Re-run each case with an unexpected status up to N times in fresh workers; a status that changes is flake")
      ->capture_default_str()->check(whole_number(0, 100))->group("Baselines");
  cmd->add_option("--resume", a->resume,
                  "Finish the run in DIR (stopped by Ctrl-C, a kill or a power cut) with the settings it began with")
      ->check(CLI::ExistingDirectory);
  cmd->callback([&run, a, cmd] {
    if (!a->resume.empty()) {
      std::string other;
      for (const CLI::Option* o : cmd->get_options())
        if (o->get_name() != "--resume" && o->count() > 0 && other.empty()) other = o->get_name();
      run = [a, other] {
        if (!other.empty())
          throw UsageError(other + ": --resume takes the run's settings from DIR/journal.jsonl; give it alone");
        return resume_conform(a->resume);
      };
      return;
    }
    run = [a] { return run_conform(*a); };
  });

  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("merge", "Join the results and reports of conform --shard K/N runs into one");
  set_footer(*merge, "Exit codes: the merged run's verdict, as conform's.",
             {"pcphong merge shard-1 shard-2 shard-3 shard-4 --out conform", "pcphong merge shard-* --out conform"});
  merge->add_option("DIR", m->dirs, "The shards' --out directories")->required();
  merge->add_option("--out", m->out, "Directory for the merged results.json, junit.xml and report/")->required();
  merge->callback([&run, m] { run = [m] { return run_merge(*m); }; });
}

}  // namespace pcphong::cli
