#include "cli/conform_results.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <map>

#include "analysis/trade.h"
#include "cli/common.h"
#include "io/image_io.h"
#include "report/html_report.h"

namespace pcphong::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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

}  // namespace

std::string folder_name(std::string model) {
  std::replace(model.begin(), model.end(), ':', '_');
  return model;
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

json report_case(const CaseReport& c) {
  json j = case_json(c);
  j["dir"] = "cases/" + folder_name(c.model) + "/" + c.name;
  return j;
}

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


}  // namespace pcphong::cli
