// What conform and merge write when the cases and jobs are done: results.json, junit.xml, the
// published report, and the printed summary with the one verdict (cmd_conform.cpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/report.h"

namespace pcphong::cli {

// A model's folder name: ':' would read as a URL scheme in the report's relative links.
std::string folder_name(std::string model);

// Case i belongs to shard K of N when i mod N = K - 1.
struct Shard {
  int k = 1, n = 1;
  bool owns(int index) const { return index % n == k - 1; }
};

// Machine, date, version, git revision, command line, and the GL renderer the cases met.
nlohmann::json provenance(const std::vector<CaseReport>& cases);

// The case JSON the report reads: case_json plus its folder.
nlohmann::json report_case(const CaseReport& c);

// Writes DIR/results.json and DIR/junit.xml, builds the report in `partial` and publishes it as
// DIR/report, prints the summary; returns the exit code of the verdict.
int finish(const std::filesystem::path& out, const std::filesystem::path& partial, nlohmann::json cases,
           const nlohmann::json& jobs, const nlohmann::json& provenance, Shard shard);

}  // namespace pcphong::cli
