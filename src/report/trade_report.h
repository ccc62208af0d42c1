// The trade table as Markdown, CSV, JSON, and an SVG plot of error against time per scene with the
// Pareto front marked. The SVG is written directly: one scatter plot per scene needs no plotting
// library (Debian's are Python or gnuplot, a second runtime for ~80 lines of markup).
#pragma once
#include <string>
#include <vector>

#include "analysis/trade.h"

namespace pcphong {

std::string trade_markdown(const std::vector<TradeRow>& rows, const std::string& header);
std::string trade_csv(const std::vector<TradeRow>& rows);
std::string trade_json(const std::vector<TradeRow>& rows, const std::string& header);
std::string trade_svg(const std::vector<TradeRow>& rows);

// Rows on the Pareto front of their scene (no other row is both faster and at most as wrong,
// by median time and percent of pixels over 1 LSB), Mesa excluded.
std::vector<bool> pareto_front(const std::vector<TradeRow>& rows);

}  // namespace pcphong
