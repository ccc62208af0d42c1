#include "cli/run_status.h"

#include <fstream>
#include <sstream>

#include "cli/common.h"

namespace pcphong::cli {
namespace {

struct StatusInfo {
  Status status;
  const char* name;
  int severity, exit_code;
};

// In the order of enum Status; severities rank them for the exit code (README, "Exit codes").
constexpr StatusInfo kStatuses[] = {
    {Status::Pass, "pass", 1, kExitPass},
    {Status::Warn, "warn", 2, kExitWarning},
    {Status::Fail, "fail", 3, kExitFailure},
    {Status::Crash, "crash", 6, kExitCrash},
    {Status::Timeout, "timeout", 5, kExitTimeout},
    {Status::Resource, "resource", 7, kExitResource},
    {Status::Error, "error", 8, kExitFileError},
    {Status::Skip, "skip", 0, kExitPass},
    {Status::ExpectedFail, "expected-fail", 0, kExitPass},
    {Status::KnownFlake, "known-flake", 0, kExitPass},
    {Status::Flake, "flake", 0, kExitPass},
    {Status::UnexpectedPass, "unexpected-pass", 4, kExitUnexpectedPass},
};

const StatusInfo& info(Status s) { return kStatuses[int(s)]; }

// The file's lines without comments and blank lines, with their numbers.
std::vector<std::pair<int, std::string>> content_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    std::size_t first = 0;
    while (first < line.size() && std::isspace(static_cast<unsigned char>(line[first]))) ++first;
    if (first < line.size()) lines.emplace_back(n, line.substr(first));
  }
  return lines;
}

std::vector<std::regex> read_regexes(const std::string& path) {
  std::vector<std::regex> out;
  for (const auto& [n, line] : content_lines(path)) try {
      out.emplace_back(line, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw UsageError(path + ":" + std::to_string(n) + ": '" + line + "' is not a regular expression (" + e.what() + ")");
    }
  return out;
}

bool any_match(const std::vector<std::regex>& res, const std::string& name, const std::string& model) {
  const std::string key = name + "," + model;
  for (const std::regex& re : res)
    if (std::regex_search(key, re)) return true;
  return false;
}

}  // namespace

const char* status_name(Status s) { return info(s).name; }

std::optional<Status> parse_status(const std::string& name) {
  for (const StatusInfo& i : kStatuses)
    if (name == i.name) return i.status;
  return std::nullopt;
}

const std::vector<Status>& all_statuses() {
  static const std::vector<Status> all = [] {
    std::vector<Status> v;
    for (const StatusInfo& i : kStatuses) v.push_back(i.status);
    return v;
  }();
  return all;
}

bool is_success(Status s) { return info(s).exit_code == kExitPass; }
int exit_code(Status s) { return info(s).exit_code; }
int severity(Status s) { return info(s).severity; }

Status status_of_verdict(const std::string& v) {
  return v == "pass" ? Status::Pass : v == "warning" ? Status::Warn : v == "failure" ? Status::Fail : Status::Error;
}

Status case_status_of(const nlohmann::json& c) {
  if (c.contains("status"))
    if (const auto s = parse_status(c["status"].get<std::string>())) return *s;
  return status_of_verdict(c.value("verdict", "error"));
}

void Baseline::read_expectations(const std::string& path) {
  for (const auto& [n, line] : content_lines(path)) {
    const std::string where = path + ":" + std::to_string(n) + ": ";
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) f.push_back(field);
    if (f.size() != 3) throw UsageError(where + "'" + line + "' is not case,model,status");
    const std::optional<Status> s = parse_status(f[2]);
    if (!s || *s == Status::Pass || is_success(*s))
      throw UsageError(where + "'" + f[2] + "' is not an expected status (warn, fail, crash, timeout, resource, error)");
    if (!expected_.emplace(std::pair(f[0], f[1]), *s).second) throw UsageError(where + f[0] + "," + f[1] + " is given twice");
  }
}

void Baseline::read_flakes(const std::string& path) { flakes_ = read_regexes(path); }
void Baseline::read_skips(const std::string& path) { skips_ = read_regexes(path); }

bool Baseline::skipped(const std::string& name, const std::string& model) const { return any_match(skips_, name, model); }

Status Baseline::judge(Status raw, const std::string& name, const std::string& model) const {
  const auto e = expected_.find({name, model});
  if (raw == Status::Pass) return e != expected_.end() ? Status::UnexpectedPass : Status::Pass;
  if (e != expected_.end() && e->second == raw) return Status::ExpectedFail;
  if (any_match(flakes_, name, model)) return Status::KnownFlake;
  return raw;
}

std::string failures_csv(const std::vector<CaseOutcome>& cases) {
  std::string csv = "# The expectations that make this run green (pcphong conform --expectations): case,model,status\n";
  for (const CaseOutcome& c : cases)
    if (c.raw != Status::Pass && c.raw != Status::Skip && c.status != Status::KnownFlake && c.status != Status::Flake)
      csv += c.name + "," + c.model + "," + status_name(c.raw) + "\n";
  return csv;
}

}  // namespace pcphong::cli
