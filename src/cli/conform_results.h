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

// Machine, date, version, git revision and command line.
nlohmann::json provenance();
// Adds the GL renderer and Mesa version the first case that ran met.
void add_gl_provenance(nlohmann::json& provenance, const nlohmann::json& cases);

// The case JSON the report reads: case_json plus its folder.
nlohmann::json report_case(const CaseReport& c);

// Writes DIR/results.json and DIR/junit.xml, builds the report in `partial` and publishes it as
// DIR/report, prints the summary; returns the exit code of the verdict.
// `interrupted`: the run was stopped (Ctrl-C) with `done` of `planned` cases run; results.json says so.
struct Interruption {
  bool interrupted = false;
  std::size_t done = 0, planned = 0;
};
int finish(const std::filesystem::path& out, const std::filesystem::path& partial, nlohmann::json cases,
           const nlohmann::json& jobs, const nlohmann::json& provenance, Shard shard, Interruption stop = {});

}  // namespace pcphong::cli
