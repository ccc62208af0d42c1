// pcphong error-table: the t_w models against eq. 5, next to the paper's claims.
#include <cstdio>
#include <memory>
#include <sstream>

#include "analysis/error_table.h"
#include "cli/commands.h"
#include "cli/common.h"

namespace pcphong::cli {

namespace {

struct TableArgs {
  std::string h = "0.5,1.5,2,3,4,5,10,30,100";
  std::string models = "affine,quadratic,piecewise,cubic,minimax:2,minimax:3,minimax:4,subdiv:8,newton";
  int pixels = 257;
};

std::vector<double> parse_h_list(const std::string& s) {
  std::vector<double> out;
  for (const std::string& item : split_list(s)) {
    char* end = nullptr;
    const double h = std::strtod(item.c_str(), &end);
    if (*end != '\0' || !(h > 0) || !(h <= 1e6)) throw UsageError("--ratios: '" + item + "' is not a ratio in (0, 1e6]");
    out.push_back(h);
  }
  if (out.empty()) throw UsageError("--ratios: '" + s + "' names no ratio");
  return out;
}

int run_error_table(const TableArgs& a) {
  const std::vector<double> hs = parse_h_list(a.h);
  const std::vector<std::string> models = split_list(a.models);
  if (models.empty()) throw UsageError("--models: '" + a.models + "' names no model");
  for (const std::string& m : models) check_model(m);
  std::printf("%s", error_table_markdown(hs, models, a.pixels).c_str());
  return kExitPass;
}

}  // namespace

void register_models(CLI::App& app, Action& run) {
  auto a = std::make_shared<TableArgs>();
  CLI::App* cmd = app.add_subcommand("error-table", "Measure every t_w model against eq. 5 and check the paper's claims");
  set_footer(*cmd, "", {"pcphong error-table", "pcphong error-table --ratios 2,3,5,10 --models piecewise,cubic,minimax:3"});
  cmd->add_option("--ratios", a->h, "Comma-separated span ratios h = Z_B / Z_A, each in (0, 1e6]")->capture_default_str();
  cmd->add_option("--models", a->models, "Comma-separated models")->capture_default_str();
  cmd->add_option("--pixels", a->pixels, "Pixels in the measured span")->capture_default_str()->check(whole_number(3, 100000));
  cmd->callback([&run, a] { run = [a] { return run_error_table(*a); }; });
}

}  // namespace pcphong::cli
