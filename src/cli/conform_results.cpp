#include "cli/conform_results.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>

#include "analysis/trade.h"
#include "cli/run_status.h"
#include "cli/common.h"
#include "io/image_io.h"
#include "report/html_report.h"

namespace pcphong::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The verdict over cases and jobs: the most severe status (a job's failure is a fail, its error an
// error), its exit code, and a line that counts every status present.
struct Overall {
  std::string verdict, status, line;
  int exit_code = kExitPass;
};

Overall overall(const json& cases, const json& jobs) {
  std::map<Status, int> n;
  std::vector<std::string> errors;
  Status worst = Status::Pass;
  auto note = [&](Status s) {
    ++n[s];
    if (severity(s) > severity(worst)) worst = s;
  };
  for (const json& c : cases) {
    note(case_status_of(c));
    if (case_status_of(c) == Status::Error) errors.push_back(c["scene"].get<std::string>() + ": " + c["error"].get<std::string>());
  }
  for (const auto& [name, j] : jobs.items()) {
    const std::string s = j["status"];
    if (s.rfind("error", 0) == 0) errors.push_back(name + ": " + s), worst = severity(worst) > severity(Status::Error) ? worst : Status::Error;
    if (s == "failure" && severity(Status::Fail) > severity(worst)) worst = Status::Fail;
  }
  Overall o;
  o.status = is_success(worst) ? "pass" : status_name(worst);
  o.exit_code = exit_code(worst);
  // The report's verdict classes: pass, warning, failure, error.
  o.verdict = o.exit_code == kExitPass ? "pass" : worst == Status::Warn ? "warning"
              : worst == Status::Fail || worst == Status::UnexpectedPass ? "failure" : "error";
  std::string v = o.status;
  for (char& ch : v) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  o.line = v + ": " + std::to_string(cases.size()) + " cases";
  for (Status s : all_statuses())
    if (n[s] || s == Status::Pass) o.line += ", " + std::to_string(n[s]) + " " + status_name(s);
  // The first errors by name (a scene that cannot be read, a job that threw); the cases are listed below.
  for (std::size_t i = 0; i < errors.size() && i < 3; ++i) o.line += "; " + errors[i];
  if (errors.size() > 3) o.line += "; and " + std::to_string(errors.size() - 3) + " more errors";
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

// The summary: one row per model with a column for each status the run met, one per job, then the
// first 25 cases of an unexpected status with their folders.
void print_summary(const json& cases, const json& jobs) {
  struct Row {
    std::map<Status, int> n;
    int cases = 0;
    double min_identical = 100, max_lsb = 0;
  };
  std::map<std::string, Row> rows;
  std::vector<std::string> order;
  std::vector<Status> columns;
  for (const json& c : cases) {
    const std::string m = c["model"];
    if (!rows.count(m)) order.push_back(m);
    Row& r = rows[m];
    const Status s = case_status_of(c);
    ++r.cases, ++r.n[s];
    if (std::find(columns.begin(), columns.end(), s) == columns.end()) columns.push_back(s);
    if (c["verdict"] != "error") {
      r.min_identical = std::min(r.min_identical, c["identical_percent"].get<double>());
      r.max_lsb = std::max(r.max_lsb, c["max_error_lsb"].get<double>());
    }
  }
  std::sort(columns.begin(), columns.end());
  std::printf("%-14s %6s", "model", "cases");
  for (Status s : columns) std::printf(" %*s", std::max(6, int(std::strlen(status_name(s)))), status_name(s));
  std::printf(" %12s %8s\n", "identical %", "max LSB");
  for (const std::string& m : order) {
    const Row& r = rows[m];
    std::printf("%-14s %6d", m.c_str(), r.cases);
    for (Status s : columns) {
      const auto it = r.n.find(s);
      std::printf(" %*d", std::max(6, int(std::strlen(status_name(s)))), it == r.n.end() ? 0 : it->second);
    }
    std::printf(" %12.3f %8.0f\n", r.min_identical, r.max_lsb);
  }
  for (const auto& [name, j] : jobs.items()) std::printf("%-14s %s\n", name.c_str(), j["status"].get<std::string>().c_str());
  int listed = 0, unexpected = 0;
  for (const json& c : cases)
    if (!is_success(case_status_of(c)) && case_status_of(c) != Status::Pass) ++unexpected;
  for (const json& c : cases) {
    const Status s = case_status_of(c);
    if (is_success(s) || s == Status::Pass || listed == 25) continue;
    if (listed++ == 0) std::printf("unexpected (%d%s):\n", unexpected, unexpected > 25 ? ", the first 25" : "");
    std::printf("  %-15s %s,%s  %s\n", status_name(s), c.value("case", "").c_str(), c.value("model", "").c_str(),
                c.value("dir", "").c_str());
  }
}

}  // namespace

std::string folder_name(std::string model) {
  std::replace(model.begin(), model.end(), ':', '_');
  return model;
}


json provenance() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  json p = {{"machine", machine_description()}, {"date", date}, {"pcphong", PCPHONG_VERSION},
            {"git revision", PCPHONG_GIT_REVISION}, {"command line", command_line()}};
  return p;
}

void add_gl_provenance(json& p, const json& cases) {
  for (const json& c : cases)
    if (c.contains("gl_renderer")) {
      p["GL renderer"] = c["gl_renderer"];
      p["Mesa version"] = c["mesa_version"];
      return;
    }
}

json report_case(const CaseReport& c) {
  json j = case_json(c);
  j["dir"] = "cases/" + folder_name(c.model) + "/" + c.name;
  return j;
}

int finish(const fs::path& out, const fs::path& partial, json cases, const json& jobs, const json& prov, Shard shard,
           Interruption stop) {
  std::sort(cases.begin(), cases.end(), [](const json& a, const json& b) { return a["index"] < b["index"]; });
  Overall o = overall(cases, jobs);
  if (stop.interrupted)
    o.line = "INTERRUPTED after " + std::to_string(stop.done) + " of " + std::to_string(stop.planned) + " cases; " + o.line;
  json results = {{"provenance", prov}, {"shard", {{"k", shard.k}, {"n", shard.n}}}, {"cases", cases}, {"jobs", jobs},
                  {"verdict", o.verdict}, {"status", o.status}, {"exit_code", o.exit_code}, {"verdict_line", o.line},
                  {"selftest", selftest_pixel(cases)}};
  if (stop.interrupted) results["interrupted"] = {{"done", stop.done}, {"planned", stop.planned}};
  write_text_file((out / "results.json").string(), results.dump(1) + "\n");
  write_text_file((out / "junit.xml").string(), junit_xml(cases));
  write_html_report(partial.string(), results);
  publish_directory(partial.string(), (out / "report").string());

  print_summary(cases, jobs);
  std::printf("conform: %s\nreport: %s\n", o.line.c_str(), (out / "report" / "index.html").string().c_str());
  return o.exit_code;
}


}  // namespace pcphong::cli
