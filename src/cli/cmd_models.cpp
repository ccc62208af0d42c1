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

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<double> parse_h_list(const std::string& s) {
  std::vector<double> out;
  for (const std::string& item : split(s)) {
    char* end = nullptr;
    const double h = std::strtod(item.c_str(), &end);
    if (*end != '\0' || !(h > 0) || !(h <= 1e6)) throw UsageError("--h: '" + item + "' is not a ratio in (0, 1e6]");
    out.push_back(h);
  }
  return out;
}

int run_error_table(const TableArgs& a) {
  const std::vector<double> hs = parse_h_list(a.h);
  const std::vector<std::string> models = split(a.models);
  for (const std::string& m : models) check_model(m);
  std::printf("Maximal error of each model's t_w against eq. 5 over one span of %d pixels, Z_A = 1, Z_B = h.\n", a.pixels);
  std::printf("abs = max|p - t_w|; rel = max|p - t_w|/t_w (t_v > 0); angle = normal swinging 90 degrees;\n");
  std::printf("diffuse = 8-bit change of N.L for that normal lit along N_l. For the polynomial models these\n");
  std::printf("measure the polynomial itself; 'rendered' is the renderer's abs error and 'used' what it ran at\n");
  std::printf("that h (exact where the polynomial cannot follow h, see the README).\n\n");
  std::printf("| model | h | abs | rel | angle (deg) | diffuse (LSB) | rendered | used |\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& m : models)
    for (double h : hs) {
      const ErrorRow r = measure_model(m, h, a.pixels);
      std::printf("| %s | %g | %.3g | %.3g | %.3g | %.3g | %.3g | %s |\n", m.c_str(), h, r.max_abs, r.max_rel,
                  r.max_angle_deg, r.max_diffuse_lsb, r.rendered_abs, r.used.c_str());
    }
  std::printf("\nThe paper's claims (\"maximal relative error\", measure unstated), checked under each measure:\n\n");
  std::printf("| model | h | claimed | abs | holds | rel | holds | angle / 90 deg | holds |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const PaperClaim& c : paper_claims()) {
    const ErrorRow r = measure_model(c.model, c.h, a.pixels);
    const double angle_share = r.max_angle_deg / 90.0;
    auto yes = [&](double v) { return v <= c.claimed ? "yes" : "NO"; };
    std::printf("| %s | %g | %.2f %% | %.2f %% | %s | %.2f %% | %s | %.2f %% | %s |\n", c.model.c_str(), c.h, 100 * c.claimed,
                100 * r.max_abs, yes(r.max_abs), 100 * r.max_rel, yes(r.max_rel), 100 * angle_share, yes(angle_share));
  }
  return kExitPass;
}

}  // namespace

void register_models(CLI::App& app, Action& run) {
  auto a = std::make_shared<TableArgs>();
  CLI::App* cmd = app.add_subcommand("error-table", "Measure every t_w model against eq. 5 and check the paper's claims");
  cmd->add_option("--h", a->h, "Comma-separated span ratios h = Z_B / Z_A")->capture_default_str();
  cmd->add_option("--models", a->models, "Comma-separated models")->capture_default_str();
  cmd->add_option("--pixels", a->pixels, "Pixels in the measured span")->capture_default_str()->check(CLI::Range(3, 100000));
  cmd->callback([&run, a] { run = [a] { return run_error_table(*a); }; });
}

}  // namespace pcphong::cli
