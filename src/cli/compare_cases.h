// One compared case, as `compare` and `conform` run it: render the scene from one camera with the
// CPU and with Mesa, compare, and write the case's images and result.json.
#pragma once
#include <string>
#include <vector>

#include "cli/common.h"
#include "compare/report.h"

namespace pcphong::cli {

// How a case is run and judged.
struct CaseSettings {
  CommonOptions o;         // size, viewport, render options (the model among them)
  std::string against;     // smooth | noperspective | gouraud (Interp)
  CompareThresholds t;
  bool bounds = false;     // judge each pixel against the model's analytic bound
  std::string out;         // not empty: write <out>/<case name>/...
  bool inspector = false;  // also <out>/<case name>/pixels.js, the report's pixel inspector data
};

// The settings for a case of `scene`: as given, except that exact and affine (of the built-in
// renderer) on a scene with material inputs are judged against their bound, as the
// approximations are: its texture term allows a read on a neighbouring texel, which float
// rounding of uv can cause whatever the model (docs/textures.md). The double reference records
// no bound, and its coordinates carry only double's rounding, far below an 8-bit weight step: its
// case is judged by the thresholds.
CaseSettings settings_for_scene(CaseSettings s, const Scene& scene, bool builtin_cpu);

// Mesa `noperspective` for screen-linear models, `gouraud` (its twin) for gouraud, `smooth` for
// the others.
std::string default_against(const std::string& model);

// The two frames of a case, kept from case to case so that their storage is reused
// (Renderer::render_into): fresh frames cost a page fault a 4 KiB page, about 10 us on this VM,
// 15 ms a case at 640x480 (docs/runner.md).
struct CaseFrames {
  Image reference, candidate;
};

// `several`: the case name carries the camera (scene@camN). `frames`: where to draw (nullptr: new
// frames).
CaseReport compare_case(const Scene& scene, const std::string& scene_name, int camera, bool several,
                        const CaseSettings& s, Renderer& cpu, Renderer& mesa, CaseFrames* frames = nullptr);

// cpu.png, mesa.png, diff_xN.png, heat.png, coverage.png and result.json in `dir`.
void write_case_images(const std::string& dir, const Image& cpu, const Image& mesa, const CaseReport& c);

}  // namespace pcphong::cli
