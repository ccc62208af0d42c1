#include "report/stability_report.h"

#include <cstdio>

namespace pcphong {

std::string stability_markdown_header() {
  std::string md = "| case | h median / max | covered | coverage mismatch | float drift (LSB) |";
  for (const std::string& m : stability_models()) md += " " + m + " vs double / Mesa |";
  md += " result |\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < stability_models().size(); ++i) md += "---|";
  return md + "---|\n";
}

std::string stability_markdown_row(const StabilityResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %s | %.3g / %.3g | %zu | %.4f %% | %.0f |", r.name.c_str(), r.h_median, r.h_max, r.covered,
                r.coverage_mismatch_percent, r.float_drift_lsb);
  std::string md = buf;
  for (const ModelOutcome& m : r.models) {
    std::snprintf(buf, sizeof buf, " %.0f / %.0f%s |", m.max_vs_double, m.max_vs_mesa, m.finite ? "" : " NaN");
    md += buf;
  }
  return md + " " + (r.pass ? "pass" : "FAIL: " + r.why) + " |\n";
}

nlohmann::json stability_json(const StabilityCase& c, const StabilityResult& r) {
  nlohmann::json models = nlohmann::json::array();
  for (const ModelOutcome& m : r.models)
    models.push_back({{"model", m.model}, {"max_vs_double_lsb", m.max_vs_double}, {"max_vs_mesa_lsb", m.max_vs_mesa},
                      {"percent_over_bound", m.over_bound_percent}, {"finite", m.finite}});
  return {{"case", r.name}, {"description", c.description}, {"h_median", r.h_median}, {"h_max", r.h_max},
          {"covered", r.covered}, {"coverage_mismatch_percent", r.coverage_mismatch_percent},
          {"float_drift_lsb", r.float_drift_lsb}, {"mesa_finite", r.mesa_finite}, {"models", models},
          {"pass", r.pass}, {"why", r.why}};
}

}  // namespace pcphong
