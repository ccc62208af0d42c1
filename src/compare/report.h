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
  double cpu_ms = 0, mesa_ms = 0;
  bool bounds = false;  // judged against the model's per-pixel analytic bound
};

nlohmann::json case_json(const CaseReport& c, const CompareThresholds& t);
nlohmann::json summary_json(const std::vector<CaseReport>& cases, const CompareThresholds& t);
// One <testcase> per case; a warning or failure is a <failure> with the figures that caused it.
std::string junit_xml(const std::vector<CaseReport>& cases, const CompareThresholds& t);
// The one line printed per case, idiff style.
std::string case_line(const CaseReport& c, const CompareThresholds& t);

}  // namespace pcphong
