// Each subcommand registers itself on the app and sets `run` when it is chosen; main() calls it
// and maps exceptions to exit codes.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace pcphong::cli {

using Action = std::function<int()>;

void register_scenes(CLI::App& app, Action& run);   // scenes list | scenes export, info
void register_render(CLI::App& app, Action& run);   // render, reference
void register_compare(CLI::App& app, Action& run);  // compare
void register_models(CLI::App& app, Action& run);   // error-table
void register_trade(CLI::App& app, Action& run);    // trade
void register_stability(CLI::App& app, Action& run);  // stability
void register_conform(CLI::App& app, Action& run);    // conform, merge
void register_bench(CLI::App& app, Action& run);      // bench
void register_scaling(CLI::App& app, Action& run);    // scaling
void register_diff_runs(CLI::App& app, Action& run);  // diff-runs

}  // namespace pcphong::cli
