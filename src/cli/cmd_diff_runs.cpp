// pcphong diff-runs OLD NEW: what changed between two conform runs, as piglit's summary between
// runs shows it: regressions, fixes, other status changes, cases new and gone, and error changes
// beyond a threshold; a table on stdout and a page beside NEW's report (report/diff-runs.html).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/common.h"
#include "cli/run_status.h"
#include "io/image_io.h"

namespace pcphong::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct DiffArgs {
  std::string old_dir, new_dir, html;
  double threshold = 1.0;
};

// The kinds of change, in the order they are listed.
enum class Change { Regression, Fix, StatusChange, ErrorChange, New, Gone };
const char* change_name(Change c, bool plural = false) {
  constexpr const char* names[] = {"regression", "fix", "status change", "error change", "new", "gone"};
  constexpr const char* plurals[] = {"regressions", "fixes", "status changes", "error changes", "new", "gone"};
  return (plural ? plurals : names)[int(c)];
}

struct Row {
  Change change;
  std::string name, model;
  const json* old_case = nullptr;
  const json* new_case = nullptr;
};

using Key = std::pair<std::string, std::string>;  // case, model

json read_results(const std::string& dir) {
  const std::string path = (fs::path(dir) / "results.json").string();
  try {
    json r = json::parse(read_text_file(path));
    if (!r.contains("cases")) throw std::runtime_error("no cases");
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a conform results file (" + e.what() + ")");
  }
}

std::map<Key, const json*> by_key(const json& results) {
  std::map<Key, const json*> m;
  for (const json& c : results["cases"]) m[{c.value("case", ""), c.value("model", "")}] = &c;
  return m;
}

// A case's largest error, or NaN where it has none (it could not run).
double max_lsb(const json* c) { return c && c->contains("max_error_lsb") ? (*c)["max_error_lsb"].get<double>() : NAN; }

std::vector<Row> diff(const json& old_results, const json& new_results, double threshold) {
  const auto olds = by_key(old_results), news = by_key(new_results);
  std::vector<Row> rows;
  for (const auto& [key, n] : news) {
    const auto o = olds.find(key);
    if (o == olds.end()) {
      rows.push_back({Change::New, key.first, key.second, nullptr, n});
      continue;
    }
    const Status before = case_status_of(*o->second), after = case_status_of(*n);
    const double d = std::fabs(max_lsb(n) - max_lsb(o->second));
    if (is_success(before) && !is_success(after)) rows.push_back({Change::Regression, key.first, key.second, o->second, n});
    else if (!is_success(before) && is_success(after)) rows.push_back({Change::Fix, key.first, key.second, o->second, n});
    else if (before != after) rows.push_back({Change::StatusChange, key.first, key.second, o->second, n});
    else if (d > threshold) rows.push_back({Change::ErrorChange, key.first, key.second, o->second, n});
  }
  for (const auto& [key, o] : olds)
    if (!news.count(key)) rows.push_back({Change::Gone, key.first, key.second, o, nullptr});
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.change < b.change; });
  return rows;
}

std::string status_text(const json* c) { return c ? status_name(case_status_of(*c)) : "-"; }

std::string lsb_text(const json* c) {
  const double v = max_lsb(c);
  return std::isnan(v) ? "-" : std::to_string(int(v));
}

std::string escape(const std::string& s) {
  std::string o;
  for (char ch : s) o += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : ch == '"' ? "&quot;" : std::string(1, ch);
  return o;
}

// A link to the case in a run's report page (its #case= anchor), from the page at `page_dir`.
std::string case_link(const json* c, const fs::path& run_dir, const fs::path& page_dir, const std::string& text) {
  if (!c || !c->contains("index")) return escape(text);
  const fs::path index = fs::relative(fs::absolute(run_dir) / "report" / "index.html", fs::absolute(page_dir));
  return "<a href=\"" + escape(index.string()) + "#case=" + std::to_string((*c)["index"].get<int>()) + "\">" + escape(text) + "</a>";
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string html_page(const std::vector<Row>& rows, const DiffArgs& a, const fs::path& page_dir) {
  std::string h = "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>pcphong diff-runs</title>\n"
                  "<style>body{font-family:sans-serif}td,th{padding:2px 8px;text-align:left}"
                  ".regression{background:#ffc0c0}.fix{background:#c8f0c8}</style></head><body>\n"
                  "<h1>Changes between two conform runs</h1>\n<p>Old: " + escape(a.old_dir) + "<br>New: " + escape(a.new_dir) +
                  "<br>Error changes: max LSB moved by more than " + number_text(a.threshold) + "</p>\n";
  h += "<table><tr><th>change</th><th>case</th><th>model</th><th>old</th><th>new</th><th>old max LSB</th><th>new max LSB</th></tr>\n";
  for (const Row& r : rows)
    h += "<tr class=\"" + std::string(r.change == Change::Regression ? "regression" : r.change == Change::Fix ? "fix" : "") +
         "\"><td>" + change_name(r.change) + "</td><td>" + escape(r.name) + "</td><td>" + escape(r.model) + "</td><td>" +
         case_link(r.old_case, a.old_dir, page_dir, status_text(r.old_case)) + "</td><td>" +
         case_link(r.new_case, a.new_dir, page_dir, status_text(r.new_case)) + "</td><td>" + lsb_text(r.old_case) +
         "</td><td>" + lsb_text(r.new_case) + "</td></tr>\n";
  if (rows.empty()) h += "<tr><td colspan=\"7\">No changes.</td></tr>\n";
  return h + "</table>\n</body></html>\n";
}

int run_diff(const DiffArgs& a) {
  const json old_results = read_results(a.old_dir), new_results = read_results(a.new_dir);
  const std::vector<Row> rows = diff(old_results, new_results, a.threshold);
  std::map<Change, int> n;
  std::printf("%-14s %-28s %-14s %-15s %-15s %8s %8s\n", "change", "case", "model", "old", "new", "old LSB", "new LSB");
  for (const Row& r : rows) {
    ++n[r.change];
    std::printf("%-14s %-28s %-14s %-15s %-15s %8s %8s\n", change_name(r.change), r.name.c_str(), r.model.c_str(),
                status_text(r.old_case).c_str(), status_text(r.new_case).c_str(), lsb_text(r.old_case).c_str(),
                lsb_text(r.new_case).c_str());
  }
  std::string line;
  for (Change c : {Change::Regression, Change::Fix, Change::StatusChange, Change::ErrorChange, Change::New, Change::Gone})
    line += (line.empty() ? "" : ", ") + std::to_string(n[c]) + " " + change_name(c, n[c] != 1);
  const fs::path page = a.html.empty() ? fs::path(a.new_dir) / "report" / "diff-runs.html" : fs::path(a.html);
  if (a.html.empty() && !fs::exists(page.parent_path())) {
    std::printf("diff-runs: %s (no report folder in %s for the page)\n", line.c_str(), a.new_dir.c_str());
  } else {
    write_text_file(page.string(), html_page(rows, a, page.parent_path()));
    std::printf("diff-runs: %s\npage: %s\n", line.c_str(), page.string().c_str());
  }
  return n[Change::Regression] ? kExitFailure : kExitPass;
}

}  // namespace

void register_diff_runs(CLI::App& app, Action& run) {
  auto a = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand("diff-runs", "What changed between two conform runs: regressions, fixes, status "
                                                  "and error changes, cases new and gone");
  set_footer(*cmd, "Exit codes: 0 no regression, 2 a regression (a case that succeeded fails now), 4 a folder without "
                   "results.json, 5 usage error.",
             {"pcphong diff-runs out/yesterday out/today", "pcphong diff-runs old new --threshold 2 --html changes.html"});
  cmd->add_option("OLD", a->old_dir, "The earlier conform --out folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("NEW", a->new_dir, "The later conform --out folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--threshold", a->threshold, "An error change is a max LSB moved by more than this")
      ->capture_default_str()->check(number(0, 255));
  cmd->add_option("--html", a->html, "Write the page here instead of NEW/report/diff-runs.html");
  cmd->callback([&run, a] { run = [a] { return run_diff(*a); }; });
}

}  // namespace pcphong::cli
