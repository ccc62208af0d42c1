// Machine-readable reports of comparisons: result.json per case, results.json, JUnit XML.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/compare.h"

namespace pcphong {

// One compared case: a scene seen from one camera, CPU model against one Mesa configuration.
struct CaseReport {
  std::string name;  // scene, or scene@camera when several cameras are compared
  std::string scene, camera, model, against, backend, driver, gl_renderer, mesa_version;
  CompareResult result;
  CompareThresholds thresholds;  // what the verdict was judged against
  // The case's wall time (both renders and the comparison): JUnit's test duration, no
  // measure of a renderer's speed, which is the trade's and bench's (repeated, warmed-up frames).
  double case_seconds = 0;
  bool bounds = false;  // judged against the model's per-pixel analytic bound
  std::string error;    // not empty: the case could not run (unreadable scene, GL error); no verdict
  std::string failure;  // with error: crash | timeout | resource when the renderer's worker died, hung or ran out of memory
  int index = 0;        // its place in the full case list (conform, shards and merge)
};

// "pass", "warning", "failure", or "error" for a case that could not run.
std::string case_status(const CaseReport& c);
nlohmann::json case_json(const CaseReport& c);
nlohmann::json summary_json(const std::vector<CaseReport>& cases);
// One <testcase> per case; a warning or failure is a <failure> with the figures that caused it, an
// error an <error>. Where a case has a runner "status" (conform), it decides: a success is a pass
// (skip a <skipped/>), warn, fail and unexpected-pass a <failure>, crash, timeout, resource and
// error an <error>.
std::string junit_xml(const std::vector<CaseReport>& cases);
// The same from the "cases" array of summary_json (conform's merge of shards).
std::string junit_xml(const nlohmann::json& cases);
// The one line printed per case, idiff style.
std::string case_line(const CaseReport& c);

}  // namespace pcphong
