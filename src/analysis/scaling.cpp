#include "analysis/scaling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/timing.h"
#include "core/format_number.h"
#include "core/renderer.h"
#include "scene/builtin_scenes.h"

namespace pcphong {
namespace {

std::size_t triangle_count(const Scene& s) {
  std::size_t n = 0;
  for (const Instance& i : s.instances)
    if (s.meshes[i.mesh].topology == Topology::Triangles) n += s.meshes[i.mesh].indices.size() / 3;
  return n;
}

ScalingRow measure(const std::string& sweep, const Scene& scene, ViewportSize size, const ScalingOptions& o, Renderer& cpu) {
  const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, size);
  ScalingRow r;
  r.sweep = sweep;
  r.scene = scene.name;
  r.width = size.width;
  r.height = size.height;
  r.triangles = triangle_count(scene);
  Image frame;
  r.llvmpipe_ms = time_llvmpipe_fastest(scene, view, o.threads, o.repeat, frame, r.lp_num_threads).median;
  RenderOptions ro;
  ro.model = o.model;
  ro.threads = o.threads;
  ro.colour8 = true;
  r.cpu_ms = time_frames(cpu, scene, view, ro, o.repeat, frame).median;
  r.cpu_setup_ms = std::stod(frame.metadata.at("setup_ms"));
  r.cpu_raster_ms = std::stod(frame.metadata.at("raster_ms"));
  for (std::uint8_t c : frame.covered) r.shaded_pixels += c;
  return r;
}

// A log-log panel: data range rounded out to decades, placed at (ox, oy) with size (w, h).
struct LogPanel {
  double ox, oy, w, h, x0, x1, y0, y1;  // x0..x1, y0..y1: log10 of the data range
  double X(double v) const { return ox + (std::log10(v) - x0) / (x1 - x0) * w; }
  double Y(double v) const { return oy + h - (std::log10(v) - y0) / (y1 - y0) * h; }
  std::string axes(const std::string& title, const std::string& xlabel) const {
    std::string s = "<text x=\"" + format_number("%.0f", ox) + "\" y=\"" + format_number("%.0f", oy - 10) + "\" font-weight=\"bold\">" + title + "</text>\n";
    s += "<rect x=\"" + format_number("%.0f", ox) + "\" y=\"" + format_number("%.0f", oy) + "\" width=\"" + format_number("%.0f", w) + "\" height=\"" +
         format_number("%.0f", h) + "\" fill=\"none\" stroke=\"#888\"/>\n";
    for (int e = int(x0); e <= int(x1); ++e)
      s += "<text x=\"" + format_number("%.1f", X(std::pow(10.0, e))) + "\" y=\"" + format_number("%.0f", oy + h + 14) +
           "\" text-anchor=\"middle\">1e" + std::to_string(e) + "</text>\n";
    for (int e = int(y0); e <= int(y1); ++e)
      s += "<text x=\"" + format_number("%.0f", ox - 5) + "\" y=\"" + format_number("%.1f", Y(std::pow(10.0, e)) + 4) + "\" text-anchor=\"end\">" +
           format_number("%g", std::pow(10.0, e)) + "</text>\n";
    s += "<text x=\"" + format_number("%.0f", ox + w / 2) + "\" y=\"" + format_number("%.0f", oy + h + 30) + "\" text-anchor=\"middle\">" + xlabel + "</text>\n";
    s += "<text x=\"" + format_number("%.0f", ox - 40) + "\" y=\"" + format_number("%.0f", oy + h / 2) + "\" transform=\"rotate(-90 " +
         format_number("%.0f", ox - 40) + " " + format_number("%.0f", oy + h / 2) + ")\" text-anchor=\"middle\">ms per frame</text>\n";
    return s;
  }
  std::string line(const std::vector<std::pair<double, double>>& pts, const std::string& colour, const std::string& dash,
                   const std::string& title) const {
    std::string s = "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
                    (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + " points=\"";
    for (const auto& [x, y] : pts) s += format_number("%.1f", X(x)) + "," + format_number("%.1f", Y(y)) + " ";
    s += "\"><title>" + title + "</title></polyline>\n";
    for (const auto& [x, y] : pts)
      s += "<circle cx=\"" + format_number("%.1f", X(x)) + "\" cy=\"" + format_number("%.1f", Y(y)) + "\" r=\"3\" fill=\"" + colour + "\"><title>" +
           title + ": " + format_number("%.3g", y) + " ms at " + format_number("%.3g", x) + "</title></circle>\n";
    return s;
  }
  // Slope 1 through the last point, across the panel.
  std::string linear_through(std::pair<double, double> p) const {
    const double a = std::pow(10.0, x0), b = std::pow(10.0, x1);
    const double ya = p.second * a / p.first, yb = p.second * b / p.first;
    return "<line x1=\"" + format_number("%.1f", X(a)) + "\" y1=\"" + format_number("%.1f", Y(ya)) + "\" x2=\"" + format_number("%.1f", X(b)) + "\" y2=\"" +
           format_number("%.1f", Y(yb)) + "\" stroke=\"#bbb\" stroke-width=\"1\"><title>linear (slope 1)</title></line>\n";
  }
};

}  // namespace

std::vector<ScalingRow> measure_scaling(const ScalingOptions& o, Renderer& cpu,
                                        const std::function<void(const ScalingRow&)>& progress) {
  std::vector<ScalingRow> rows;
  for (const std::string& name : o.pixel_scenes) {
    const BuiltinScene* b = find_builtin_scene(name);
    if (!b) throw RenderError("scaling: no built-in scene '" + name + "'");
    const Scene scene = b->make();
    for (int n : o.sizes) {
      rows.push_back(measure("pixels", scene, {n, n}, o, cpu));
      progress(rows.back());
    }
  }
  for (int t : o.triangle_counts) {
    const Scene scene = sphere_of_triangles(t);
    rows.push_back(measure("triangles", scene, o.triangle_size, o, cpu));
    progress(rows.back());
  }
  return rows;
}

std::string scaling_markdown(const std::vector<ScalingRow>& rows) {
  std::string s = "| sweep | scene | size | triangles | shaded px | CPU ms | CPU set-up ms | llvmpipe ms | ratio | CPU ns/px | CPU ns/triangle |\n"
                  "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ScalingRow& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %dx%d | %zu | %zu | %.2f | %.2f | %.2f (%d) | %.3f | %.2f | %.1f |\n",
                  r.sweep.c_str(), r.scene.c_str(), r.width, r.height, r.triangles, r.shaded_pixels, r.cpu_ms, r.cpu_setup_ms,
                  r.llvmpipe_ms, r.lp_num_threads, r.llvmpipe_ms > 0 ? r.cpu_ms / r.llvmpipe_ms : 0.0,
                  r.shaded_pixels ? r.cpu_ms * 1e6 / double(r.shaded_pixels) : 0.0,
                  r.triangles ? r.cpu_ms * 1e6 / double(r.triangles) : 0.0);
    s += line;
  }
  return s;
}

std::string scaling_svg(const std::vector<ScalingRow>& rows) {
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"980\" height=\"420\" font-family=\"sans-serif\" font-size=\"11\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const struct {
    const char* sweep;
    const char* title;
    const char* xlabel;
    double ox;
  } panels[] = {{"pixels", "Time against pixel count (square viewports)", "pixels in the viewport", 70},
                {"triangles", "Time against triangle count (one sphere)", "triangles in the scene", 560}};
  for (const auto& p : panels) {
    std::map<std::string, std::vector<std::pair<double, double>>> cpu, lp;
    double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
    for (const ScalingRow& r : rows) {
      if (r.sweep != p.sweep) continue;
      const double x = r.sweep == std::string("pixels") ? double(r.width) * r.height : double(r.triangles);
      const std::string series = r.sweep == std::string("triangles") ? "sphere" : r.scene;  // one sphere, many counts
      cpu[series].push_back({x, r.cpu_ms});
      lp[series].push_back({x, r.llvmpipe_ms});
      xmin = std::min(xmin, x), xmax = std::max(xmax, x);
      ymin = std::min({ymin, r.cpu_ms, r.llvmpipe_ms}), ymax = std::max({ymax, r.cpu_ms, r.llvmpipe_ms});
    }
    if (xmax <= 0 || ymin <= 0) continue;
    const LogPanel panel{p.ox, 40, 380, 300, std::floor(std::log10(xmin)), std::ceil(std::log10(xmax)),
                         std::floor(std::log10(ymin)), std::ceil(std::log10(ymax))};
    svg += panel.axes(p.title, p.xlabel);
    int k = 0, legend = 0;
    const std::string clip = std::string("clip-") + p.sweep;
    svg += "<clipPath id=\"" + clip + "\"><rect x=\"" + format_number("%.0f", panel.ox) + "\" y=\"" + format_number("%.0f", panel.oy) +
           "\" width=\"" + format_number("%.0f", panel.w) + "\" height=\"" + format_number("%.0f", panel.h) + "\"/></clipPath>\n";
    for (const auto& [name, pts] : cpu) {
      const std::string colour = colours[k++ % 5];
      svg += "<g clip-path=\"url(#" + clip + ")\">" + panel.linear_through(pts.back()) + "</g>\n";
      svg += panel.line(pts, colour, "", name + ", CPU");
      svg += panel.line(lp[name], colour, "6 4", name + ", llvmpipe");
      for (const char* what : {"CPU", "llvmpipe"}) {
        const double ly = 56 + 14 * legend++;
        svg += "<line x1=\"" + format_number("%.0f", p.ox + 10) + "\" y1=\"" + format_number("%.0f", ly - 4) + "\" x2=\"" + format_number("%.0f", p.ox + 34) +
               "\" y2=\"" + format_number("%.0f", ly - 4) + "\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
               (what[0] == 'l' ? " stroke-dasharray=\"6 4\"" : "") + "/>\n<text x=\"" + format_number("%.0f", p.ox + 40) + "\" y=\"" +
               format_number("%.0f", ly) + "\">" + name + ", " + what + "</text>\n";
      }
    }
  }
  svg += "<text x=\"70\" y=\"410\" fill=\"#888\">grey: slope 1 (time proportional to the swept count) through each CPU series' largest point</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace pcphong
