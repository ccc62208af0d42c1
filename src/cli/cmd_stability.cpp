// pcphong stability: the numerical-extremes sweep in one table.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/stability.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/renderer_registry.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "report/stability_report.h"

namespace pcphong::cli {

namespace {

struct StabilityArgs {
  std::string out;
  std::vector<std::string> cases;
};

int run_stability(const StabilityArgs& a) {
  std::vector<const StabilityCase*> chosen;
  for (const StabilityCase& c : stability_cases())
    if (a.cases.empty() || std::find(a.cases.begin(), a.cases.end(), c.name) != a.cases.end()) chosen.push_back(&c);
  for (const std::string& n : a.cases) {
    bool known = false;
    for (const StabilityCase& c : stability_cases()) known = known || c.name == n;
    if (!known) throw UsageError("--case: unknown case '" + n + "' (pcphong stability --list)");
  }
  const auto cpu = make_cpu_renderer(), mesa = make_renderer("mesa");  // its span statistics: the C++ face
  std::string md = stability_markdown_header();
  nlohmann::json all = nlohmann::json::array();
  bool pass = true;
  for (const StabilityCase* c : chosen) {
    const StabilityResult r = run_stability_case(*c, *cpu, *mesa);
    md += stability_markdown_row(r);
    all.push_back(stability_json(*c, r));
    pass = pass && r.pass;
    std::fprintf(stderr, "stability: %s %s\n", r.name.c_str(), r.pass ? "pass" : ("FAIL: " + r.why).c_str());
  }
  std::printf("%s", md.c_str());
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    write_text_file((std::filesystem::path(a.out) / "stability.md").string(), md);
    write_text_file((std::filesystem::path(a.out) / "stability.json").string(), all.dump(1) + "\n");
  }
  std::printf("%s\n", pass ? "PASS" : "FAILURE");
  return pass ? kExitPass : kExitFailure;
}

}  // namespace

void register_stability(CLI::App& app, Action& run) {
  auto a = std::make_shared<StabilityArgs>();
  CLI::App* cmd = app.add_subcommand("stability", "Draw the numerical-extremes sweep with every model, the double path and Mesa");
  set_footer(*cmd, "Exit codes: 0 every case passed, 2 a case failed.",
             {"pcphong stability --out out/stability", "pcphong stability --list", "pcphong stability --case near-1e-6 --case h-1e6"});
  cmd->add_option("--out", a->out, "Write stability.md and stability.json here");
  cmd->add_option("--case", a->cases, "Run only these cases (repeatable)");
  auto list = std::make_shared<bool>(false);
  cmd->add_flag("--list", *list, "List the cases and exit");
  cmd->callback([&run, a, list] {
    if (*list) {
      run = [] {
        for (const StabilityCase& c : stability_cases()) std::printf("%-20s %s\n", c.name.c_str(), c.description.c_str());
        return kExitPass;
      };
    } else {
      run = [a] { return run_stability(*a); };
    }
  });
}

}  // namespace pcphong::cli
