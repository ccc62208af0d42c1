#include "compare/report.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace pcphong {
namespace {

double finite_or(double v, double alt) { return std::isfinite(v) ? v : alt; }

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

// ", differing: 3 shading, 1 depth tie, 0 coverage" where any pixel differs.
std::string differing(const CompareResult& r) {
  if (r.covered == r.identical) return "";
  std::string s = ", differing: " + std::to_string(r.differ_shading) + " shading, ";
  if (r.differ_texel) s += std::to_string(r.differ_texel) + " another texel or weight, ";
  s += std::to_string(r.differ_depth_tie) + " depth tie, " + std::to_string(r.differ_coverage) + " coverage";
  if (r.differ_unclassified) s += ", " + std::to_string(r.differ_unclassified) + " unclassified";
  return s;
}

}  // namespace

std::string case_status(const CaseReport& c) { return c.error.empty() ? verdict_name(c.result.verdict) : "error"; }

nlohmann::json case_json(const CaseReport& c) {
  const CompareResult& r = c.result;
  const CompareThresholds& t = c.thresholds;
  if (!c.error.empty())
    return {{"scene", c.scene}, {"camera", c.camera}, {"case", c.name}, {"model", c.model}, {"against", c.against},
            {"index", c.index}, {"verdict", "error"}, {"error", c.error}, {"line", case_line(c)},
            {"failure", c.failure.empty() ? nullptr : nlohmann::json(c.failure)}};
  return {{"index", c.index},
      {"scene", c.scene}, {"camera", c.camera}, {"case", c.name}, {"model", c.model}, {"against", c.against},
      {"backend", c.backend}, {"driver", c.driver}, {"gl_renderer", c.gl_renderer}, {"mesa_version", c.mesa_version},
      {"width", r.width}, {"height", r.height}, {"covered_pixels", r.covered}, {"covered_both", r.covered_both},
      {"coverage_mismatches", r.coverage_mismatches}, {"mesa_only", r.reference_only}, {"cpu_only", r.candidate_only},
      {"coverage_mismatches_at_far_plane", r.depth_ties},
      {"identical_pixels", r.identical}, {"identical_percent", r.percent(r.identical)},
      {"differing_pixels", {{"coverage", r.differ_coverage}, {"depth_tie", r.differ_depth_tie},
                            {"shading", r.differ_shading}, {"texel", r.differ_texel},
                            {"unclassified", r.differ_unclassified}}},
      {"max_error_lsb", r.max_error}, {"mean_error_lsb", r.mean_error}, {"rms_error_lsb", r.rms_error},
      {"psnr_db", finite_or(r.psnr, 999.0)},
      {"pixels_over_fail", r.over_fail}, {"percent_over_fail", r.percent(r.over_fail)},
      {"pixels_over_warn", r.over_warn}, {"percent_over_warn", r.percent(r.over_warn)},
      {"worst_pixel", {{"x", r.worst_x}, {"y", r.worst_y}, {"channel", r.worst_channel},
                       {"mesa", {r.worst_reference[0], r.worst_reference[1], r.worst_reference[2], r.worst_reference[3]}},
                       {"cpu", {r.worst_candidate[0], r.worst_candidate[1], r.worst_candidate[2], r.worst_candidate[3]}}}},
      {"thresholds", {{"fail", t.fail}, {"failpercent", t.failpercent}, {"hardfail", finite_or(t.hardfail, -1)},
                      {"warn", t.warn}, {"warnpercent", t.warnpercent}, {"coverpercent", t.coverpercent}}},
      {"judged_against_bounds", c.bounds}, {"max_bound_allowance_lsb", r.max_allowance},
      {"verdict", verdict_name(r.verdict)}, {"case_seconds", c.case_seconds}, {"line", case_line(c)}};
}

nlohmann::json summary_json(const std::vector<CaseReport>& cases) {
  nlohmann::json all = nlohmann::json::array();
  int pass = 0, warn = 0, fail = 0, errors = 0;
  for (const CaseReport& c : cases) {
    all.push_back(case_json(c));
    if (!c.error.empty()) ++errors;
    else (c.result.verdict == Verdict::Pass ? pass : c.result.verdict == Verdict::Warning ? warn : fail)++;
  }
  return {{"cases", all}, {"passed", pass}, {"warnings", warn}, {"failures", fail}, {"errors", errors}};
}

std::string case_line(const CaseReport& c) {
  if (!c.error.empty()) {
    std::string what = c.failure.empty() ? "error" : c.failure;
    for (char& ch : what) ch = char(std::toupper(static_cast<unsigned char>(ch)));
    return c.name + ": " + c.model + " vs " + c.against + ": " + what + ": " + c.error;
  }
  const CompareResult& r = c.result;
  const CompareThresholds& t = c.thresholds;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s vs %s: %zu px, %.4f%% coverage mismatch, %.3f%% identical, %.4f%% > %g LSB%s, max %.0f LSB at "
                "(%d, %d), PSNR %s%s -> %s",
                c.name.c_str(), c.model.c_str(), c.against.c_str(), r.covered, r.percent(r.coverage_mismatches),
                r.percent(r.identical), r.percent(r.over_fail), t.fail, c.bounds ? (" + bound (max " + format("%.3g", r.max_allowance) + ")").c_str() : "", r.max_error, r.worst_x,
                r.worst_y,
                std::isfinite(r.psnr) ? format("%.1f dB", r.psnr).c_str() : "inf", differing(r).c_str(),
                r.verdict == Verdict::Pass ? "PASS" : r.verdict == Verdict::Warning ? "WARNING" : "FAILURE");
  return buf;
}

std::string junit_xml(const std::vector<CaseReport>& cases) { return junit_xml(summary_json(cases)["cases"]); }

namespace {

// A case's JUnit outcome: "pass", "skipped", "failure" or "error", and the word its message gives.
std::pair<std::string, std::string> junit_outcome(const nlohmann::json& c) {
  const std::string v = c.value("verdict", "error");
  if (!c.contains("status")) return {v == "pass" ? "pass" : v == "error" ? "error" : "failure", v};
  const std::string s = c["status"];
  if (s == "skip") return {"skipped", s};
  if (s == "warn" || s == "fail" || s == "unexpected-pass") return {"failure", s};
  if (s == "crash" || s == "timeout" || s == "resource" || s == "error") return {"error", s};
  return {"pass", s};
}

}  // namespace

std::string junit_xml(const nlohmann::json& cases) {
  int failures = 0, errors = 0, skipped = 0;
  for (const nlohmann::json& c : cases) {
    const std::string o = junit_outcome(c).first;
    errors += o == "error";
    failures += o == "failure";
    skipped += o == "skipped";
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuite name=\"pcphong compare\" tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
       std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\"" +
       (skipped ? " skipped=\"" + std::to_string(skipped) + "\"" : std::string()) + ">\n";
  for (const nlohmann::json& c : cases) {
    const auto [outcome, v] = junit_outcome(c);
    const double seconds = c.value("case_seconds", 0.0);
    x += "  <testcase classname=\"pcphong." + xml_escape(c.value("model", "") + "_vs_" + c.value("against", "")) +
         "\" name=\"" + xml_escape(c.value("case", "")) + "\" time=\"" + format("%.3f", seconds) + "\">\n";
    if (outcome == "skipped")
      x += "    <skipped/>\n";
    else if (outcome == "error")
      x += "    <error message=\"" + xml_escape((v == "error" ? "" : v + ": ") + c.value("error", "")) + "\"/>\n";
    else if (outcome == "failure") {
      nlohmann::json figures = c;  // the case's duration is the testcase's time attribute already
      figures.erase("case_seconds");
      x += "    <failure message=\"" + xml_escape(v) + "\">" + xml_escape(c.value("line", "")) + "\n" +
           xml_escape(figures.dump(1)) + "</failure>\n";
    }
    x += "  </testcase>\n";
  }
  x += "</testsuite>\n";
  return x;
}

}  // namespace pcphong
