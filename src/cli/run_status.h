// A conform case's status as the conformance runners give it (docs/runner.md): what its images
// said or how its renderer failed, then what the baselines make of that. They are ranked for the
// run's exit code as piglit ranks them, pass < warn < fail < timeout < crash, then resource and
// error (a case that could not run at all); a stale baseline (unexpected-pass) ranks above fail;
// skip, expected-fail, known-flake and flake are successes, as in deqp-runner.
#pragma once
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace pcphong::cli {

enum class Status { Pass, Warn, Fail, Crash, Timeout, Resource, Error, Skip, ExpectedFail, KnownFlake, Flake, UnexpectedPass };

const char* status_name(Status s);
std::optional<Status> parse_status(const std::string& name);
// Every status, in the order above (the summary's columns).
const std::vector<Status>& all_statuses();
// A success leaves the run green (exit 0).
bool is_success(Status s);
// The exit code of a run whose most severe status is `s` (README, "Exit codes").
int exit_code(Status s);
// Higher is more severe: the run's exit code is its most severe status's.
int severity(Status s);

// What the images' verdict (compare's pass, warning, failure, or error) is as a status.
Status status_of_verdict(const std::string& verdict);
// A case of results.json's status; results written before statuses had only a verdict.
Status case_status_of(const nlohmann::json& c);

// --expectations (CSV "case,model,status" with # comments), --flakes and --skips (one regex a line,
// searched in "case,model").
class Baseline {
 public:
  // Throws UsageError for a malformed or duplicate line, naming the file and line; SceneError-like
  // std::runtime_error for a file that cannot be read.
  void read_expectations(const std::string& path);
  void read_flakes(const std::string& path);
  void read_skips(const std::string& path);

  bool skipped(const std::string& name, const std::string& model) const;
  // What the case's first try makes of `raw` (pass, warn, fail, crash, timeout, resource, error).
  Status judge(Status raw, const std::string& name, const std::string& model) const;

 private:
  std::map<std::pair<std::string, std::string>, Status> expected_;
  std::vector<std::regex> flakes_, skips_;
};

// The failures.csv that makes a run green as --expectations: one line for each case whose first
// try was not a pass (flakes and skips excepted), with its status then.
struct CaseOutcome {
  std::string name, model;
  Status raw, status;
};
std::string failures_csv(const std::vector<CaseOutcome>& cases);

}  // namespace pcphong::cli
