// The conformance report a person reads: DIR/index.html with report.js, report.css and data.js,
// opened straight from the file system (src/report/html/). The case images and pixels.js files
// are written beside it by the case runner (cli/compare_cases.h), under cases/<model>/<case>/.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace pcphong {

extern const char* const kReportIndexHtml;
extern const char* const kReportJs;
extern const char* const kReportCss;

// Writes the page and `data` (the results as conform writes them: cases, jobs, provenance,
// verdict) as data.js into `dir`.
void write_html_report(const std::string& dir, const nlohmann::json& data);

// Replaces `final_dir` by `partial_dir` so that a reader sees the old folder or the new one, never
// a half-written one: the old is moved aside, the new renamed into place, the old removed.
void publish_directory(const std::string& partial_dir, const std::string& final_dir);

}  // namespace pcphong
