#include "report/trade_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "core/format_number.h"

namespace pcphong {
namespace {

std::string kernels(const TradeRow& r) {
  std::string s;
  for (int k = 0; k < kKernelCount; ++k)
    if (r.kernel_share[std::size_t(k)] > 0.0005)
      s.append(s.empty() ? "" : " ").append(kernel_name(Kernel(k))).append(" ").append(format_number("%.1f%%", 100 * r.kernel_share[std::size_t(k)]));
  return s.empty() ? "-" : s;
}

std::string label(const TradeRow& r) { return r.model + (r.edges == "model" ? " (edges too)" : ""); }

// The scene's requirement (scene_requirements): the cheapest model for each tolerance.
std::string requirement_table(const std::vector<TradeRow>& rows, const std::string& scene) {
  std::string md = "\nWhat " + scene + " requires: the fastest model with " + format_number("%.1f", kRequiredPercent) +
                   " % of its pixels within the tolerance of Mesa smooth, and none beyond its own bound (where its bound "
                   "covers its shading; else the measured error alone).\n\n| tolerance | model | vs exact | % within | judged by |\n|---|---|---|---|---|\n";
  for (const SceneRequirement& q : scene_requirements(rows)) {
    if (q.scene != scene) continue;
    md += "| " + format_number("%.1f", q.lsb) + " LSB | " + (q.model.empty() ? "none" : q.model) + " | " +
          (q.model.empty() ? "-" : format_number("%.2fx", q.speed_vs_exact)) + " | " + (q.model.empty() ? "-" : format_number("%.3f", q.percent_within)) +
          " | " + (q.model.empty() ? "-" : q.bound_checked ? "measured and bound" : "measured") + " |\n";
  }
  return md + "\n";
}

}  // namespace

std::vector<bool> pareto_front(const std::vector<TradeRow>& rows) {
  std::vector<bool> front(rows.size(), false);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].model == "mesa") continue;
    bool dominated = false;
    for (std::size_t j = 0; j < rows.size() && !dominated; ++j) {
      if (i == j || rows[j].model == "mesa" || rows[j].scene != rows[i].scene) continue;
      const bool no_worse = rows[j].median_ms <= rows[i].median_ms && rows[j].percent_over_1 <= rows[i].percent_over_1;
      const bool better = rows[j].median_ms < rows[i].median_ms || rows[j].percent_over_1 < rows[i].percent_over_1;
      dominated = no_worse && better;
    }
    front[i] = !dominated;
  }
  return front;
}

std::string trade_markdown(const std::vector<TradeRow>& rows, const std::string& header) {
  const std::vector<bool> front = pareto_front(rows);
  std::string md = header + "\n\n";
  std::string scene;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TradeRow& r = rows[i];
    if (r.scene != scene) {
      if (!scene.empty()) md += requirement_table(rows, scene);  // the previous scene's, under its own table
      scene = r.scene;
      md += "\n### " + scene + "\n\nSpan ratio h: median " + format_number("%.3g", r.h.median) + ", p90 " + format_number("%.3g", r.h.p90) +
            ", p99 " + format_number("%.3g", r.h.p99) + ", max " + format_number("%.3g", r.h.max) + "; h > 3 on " +
            format_number("%.2f", 100 * r.h.spans_over_3) + " % of spans, " + format_number("%.2f", 100 * r.h.pixels_over_3) + " % of their pixels.\n\n";
      md += "| model | ms (median) | min-max | Mpx/s | ns/px | vs exact | max LSB | % > 1 LSB | PSNR dB | bound median / max LSB | spans by computation | Pareto |\n";
      md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    md += "| " + label(r) + " | " + format_number("%.2f", r.median_ms) + " | " + format_number("%.2f", r.min_ms) + "-" + format_number("%.2f", r.max_ms) +
          " | " + format_number("%.1f", r.mpixels_per_s) + " | " + format_number("%.1f", r.ns_per_pixel) + " | " +
          (r.model == "mesa" ? format_number("%.2fx", r.speed_vs_exact) : format_number("%.2fx", r.speed_vs_exact)) + " | " +
          (r.model == "mesa" ? "-" : format_number("%.0f", r.max_lsb)) + " | " + (r.model == "mesa" ? "-" : format_number("%.3f", r.percent_over_1)) +
          " | " + (r.model == "mesa" ? "-" : std::isfinite(r.psnr) ? format_number("%.1f", r.psnr) : "inf") + " | " +
          (r.model == "mesa" ? "-" : format_number("%.3g", r.median_bound_lsb) + " / " + format_number("%.3g", r.max_bound_lsb)) + " | " + kernels(r) + " | " + (front[i] ? "yes" : "") + " |\n";
  }
  if (!rows.empty()) md += requirement_table(rows, rows.back().scene);
  return md;
}

std::string trade_csv(const std::vector<TradeRow>& rows) {
  std::string csv = "scene,model,edges,median_ms,min_ms,max_ms,shaded_pixels,mpixels_per_s,ns_per_pixel,speed_vs_exact,"
                    "max_lsb,percent_over_1lsb,psnr_db,median_bound_lsb,max_bound_lsb,h_median,h_p90,h_p99,h_over3_span_share";
  for (int k = 0; k < kKernelCount; ++k) csv += std::string(",share_") + kernel_name(Kernel(k));
  csv += "\n";
  for (const TradeRow& r : rows) {
    csv += r.scene + "," + r.model + "," + r.edges;
    for (double v : {r.median_ms, r.min_ms, r.max_ms, double(r.shaded_pixels), r.mpixels_per_s, r.ns_per_pixel, r.speed_vs_exact,
                     r.max_lsb, r.percent_over_1, std::isfinite(r.psnr) ? r.psnr : 999.0, r.median_bound_lsb, r.max_bound_lsb, r.h.median, r.h.p90,
                     r.h.p99, r.h.spans_over_3})
      csv.append(",").append(format_number("%.6g", v));
    for (double s : r.kernel_share) csv.append(",").append(format_number("%.6g", s));
    csv += "\n";
  }
  return csv;
}

std::string trade_json(const std::vector<TradeRow>& rows, const std::string& header) {
  const std::vector<bool> front = pareto_front(rows);
  nlohmann::json all = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TradeRow& r = rows[i];
    nlohmann::json shares;
    for (int k = 0; k < kKernelCount; ++k) shares[kernel_name(Kernel(k))] = r.kernel_share[std::size_t(k)];
    all.push_back({{"scene", r.scene}, {"model", r.model}, {"edges", r.edges}, {"median_ms", r.median_ms},
                   {"min_ms", r.min_ms}, {"max_ms", r.max_ms}, {"shaded_pixels", r.shaded_pixels},
                   {"mpixels_per_s", r.mpixels_per_s}, {"ns_per_pixel", r.ns_per_pixel}, {"speed_vs_exact", r.speed_vs_exact},
                   {"max_lsb", r.max_lsb}, {"percent_over_1lsb", r.percent_over_1},
                   {"psnr_db", std::isfinite(r.psnr) ? r.psnr : 999.0}, {"median_bound_lsb", r.median_bound_lsb}, {"max_bound_lsb", r.max_bound_lsb},
                   {"h", {{"median", r.h.median}, {"p90", r.h.p90}, {"p99", r.h.p99}, {"max", r.h.max},
                          {"span_share_over_3", r.h.spans_over_3}, {"pixel_share_over_3", r.h.pixels_over_3}}},
                   {"span_share_by_computation", shares}, {"pareto", bool(front[i])},
                   {"percent_within", r.percent_within}, {"percent_over_bound", r.percent_over_bound},
                   {"bound_covers_shading", r.bound_covers_shading}});
  }
  nlohmann::json required = nlohmann::json::array();
  for (const SceneRequirement& q : scene_requirements(rows))
    required.push_back({{"scene", q.scene}, {"lsb", q.lsb}, {"model", q.model.empty() ? nlohmann::json() : nlohmann::json(q.model)},
                        {"speed_vs_exact", q.speed_vs_exact}, {"percent_within", q.percent_within},
                        {"judged_by", q.bound_checked ? "measured and bound" : "measured"}});
  return nlohmann::json({{"machine", header}, {"rows", all}, {"requirements", required}}).dump(1) + "\n";
}

std::string trade_svg(const std::vector<TradeRow>& rows) {
  const std::vector<bool> front = pareto_front(rows);
  std::vector<std::string> scenes;
  for (const TradeRow& r : rows)
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  const int cols = std::min<int>(3, int(scenes.size())), panel_w = 420, panel_h = 320;
  const int grid_rows = (int(scenes.size()) + cols - 1) / std::max(cols, 1);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(cols * panel_w) + "\" height=\"" +
                    std::to_string(grid_rows * panel_h) + "\" font-family=\"sans-serif\" font-size=\"10\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const int ox = int(s % std::size_t(cols)) * panel_w, oy = int(s / std::size_t(cols)) * panel_h;
    const int l = ox + 55, r = ox + panel_w - 15, t = oy + 25, b = oy + panel_h - 40;
    double tmin = 1e30, tmax = 0;
    for (const TradeRow& row : rows)
      if (row.scene == scenes[s]) { tmin = std::min(tmin, row.median_ms); tmax = std::max(tmax, row.median_ms); }
    tmin *= 0.9;
    tmax *= 1.1;
    // x: time (log); y: percent of pixels over 1 LSB on a log scale from 0.001 % to 100 %.
    auto X = [&](double ms) { return l + (r - l) * (std::log(ms / tmin) / std::log(tmax / tmin)); };
    auto Y = [&](double pct) { return b - (b - t) * ((std::log10(std::max(pct, 0.001)) + 3.0) / 5.0); };
    svg += "<text x=\"" + std::to_string(ox + 10) + "\" y=\"" + std::to_string(oy + 15) + "\" font-size=\"12\" font-weight=\"bold\">" +
           scenes[s] + "</text>\n";
    svg += "<rect x=\"" + std::to_string(l) + "\" y=\"" + std::to_string(t) + "\" width=\"" + std::to_string(r - l) + "\" height=\"" +
           std::to_string(b - t) + "\" fill=\"none\" stroke=\"#888\"/>\n";
    for (double pct : {0.001, 0.01, 0.1, 1.0, 10.0, 100.0})
      svg += "<text x=\"" + std::to_string(l - 5) + "\" y=\"" + format_number("%.1f", Y(pct) + 3) + "\" text-anchor=\"end\">" +
             (pct < 0.01 ? std::string("0-0.001") : format_number(pct < 1 ? "%.2g" : "%.0f", pct)) + "%</text>\n";
    svg += "<text x=\"" + std::to_string((l + r) / 2) + "\" y=\"" + std::to_string(b + 28) +
           "\" text-anchor=\"middle\">median ms per frame (log); y: pixels more than 1 LSB from Mesa smooth</text>\n";
    svg += "<text x=\"" + std::to_string(l) + "\" y=\"" + std::to_string(b + 14) + "\">" + format_number("%.3g", tmin) + "</text>\n";
    svg += "<text x=\"" + std::to_string(r) + "\" y=\"" + std::to_string(b + 14) + "\" text-anchor=\"end\">" + format_number("%.3g", tmax) + "</text>\n";
    std::vector<std::pair<double, double>> pareto;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const TradeRow& row = rows[i];
      if (row.scene != scenes[s]) continue;
      const double x = X(row.median_ms);
      if (row.model == "mesa") {
        svg += "<line x1=\"" + format_number("%.1f", x) + "\" y1=\"" + std::to_string(t) + "\" x2=\"" + format_number("%.1f", x) + "\" y2=\"" +
               std::to_string(b) + "\" stroke=\"#4a4\" stroke-dasharray=\"4 3\"/>\n<text x=\"" + format_number("%.1f", x + 3) + "\" y=\"" +
               std::to_string(t + 10) + "\" fill=\"#4a4\">Mesa llvmpipe</text>\n";
        continue;
      }
      const double y = Y(row.percent_over_1);
      if (front[i]) pareto.push_back({x, y});
      svg += "<circle cx=\"" + format_number("%.1f", x) + "\" cy=\"" + format_number("%.1f", y) + "\" r=\"3.5\" fill=\"" +
             std::string(front[i] ? "#c22" : "#68a") + "\"><title>" + label(row) + "</title></circle>\n";
      // Labels only where they can be read: the front, and points above the floor of the scale.
      if (front[i] || row.percent_over_1 > 0.001)
        svg += "<text x=\"" + format_number("%.1f", x + 5) + "\" y=\"" + format_number("%.1f", y - 4) + "\" font-size=\"8\">" + label(row) + "</text>\n";
    }
    std::sort(pareto.begin(), pareto.end());
    if (pareto.size() > 1) {
      svg += "<polyline fill=\"none\" stroke=\"#c22\" stroke-width=\"1\" points=\"";
      for (const auto& [x, y] : pareto) svg += format_number("%.1f", x) + "," + format_number("%.1f", y) + " ";
      svg += "\"/>\n";
    }
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace pcphong
