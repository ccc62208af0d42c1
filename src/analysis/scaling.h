// How frame time grows with pixel count (a fixed scene drawn at 256^2 .. 4096^2) and with triangle
// count (a sphere of 1e3 .. 1e6 triangles at a fixed size), for the CPU renderer and for llvmpipe in
// its fastest configuration (analysis/timing.h), in one run: pcphong scaling.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/renderer.h"
#include "core/view.h"

namespace pcphong {

struct ScalingRow {
  std::string sweep;  // "pixels" or "triangles"
  std::string scene;
  int width = 0, height = 0;
  std::size_t triangles = 0;      // in the scene, every instance counted
  std::size_t shaded_pixels = 0;  // drawn by the CPU renderer
  double cpu_ms = 0, cpu_setup_ms = 0, cpu_raster_ms = 0;  // medians; set-up and raster of the last frame
  double llvmpipe_ms = 0;
  int lp_num_threads = 0;
};

struct ScalingOptions {
  std::vector<int> sizes = {256, 512, 1024, 2048, 4096};        // square viewports of the pixel sweep
  std::vector<std::string> pixel_scenes = {"corridor", "spheres"};  // built-in scenes drawn at each size
  std::vector<int> triangle_counts = {1000, 10000, 100000, 1000000};
  ViewportSize triangle_size{1920, 1080};
  std::string model = "exact";
  int threads = 1;
  int repeat = 5;
};

// Every row of both sweeps, each passed to `progress` as it is measured.
std::vector<ScalingRow> measure_scaling(const ScalingOptions& options, Renderer& cpu,
                                        const std::function<void(const ScalingRow&)>& progress);

// A Markdown table of the rows, with ns per shaded pixel and per triangle.
std::string scaling_markdown(const std::vector<ScalingRow>& rows);
// Two log-log panels (time against pixels, time against triangles), CPU solid, llvmpipe dashed,
// with a grey line of slope 1 through each series' largest point: where a series lies above that
// line at the small end, a fixed cost dominates there.
std::string scaling_svg(const std::vector<ScalingRow>& rows);

}  // namespace pcphong
