// The comparison of two renders, as a library: a results struct, a verdict, and the images that
// explain it. The CLI only prints and maps the verdict to an exit code (idiff's split).
//
// The rule, on 8-bit values converted as GL does (core/image.h), with "covered" the pixels either
// image drew and err(p) the largest channel difference of a pixel both drew, in LSB:
//   FAILURE  if coverage_mismatches > coverpercent % of covered
//            or #{p : err(p) > fail} > failpercent % of covered
//            or #{p : err(p) > hardfail} > 0
//   WARNING  else if #{p : err(p) > warn} > warnpercent % of covered, or nothing is covered
//   PASS     otherwise.
// The defaults are the project's conformance bar: at most 0.01 % coverage mismatches, at most
// 0.01 % of pixels more than 1 LSB off, at least 99.9 % identical.
#pragma once
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"

namespace pcphong {

struct CompareThresholds {
  double fail = 1.0;           // LSB; a pixel fails above this
  double failpercent = 0.01;   // % of covered pixels allowed to fail
  double hardfail = std::numeric_limits<double>::infinity();  // LSB; any pixel above fails the image
  double warn = 0.0;           // LSB; a pixel warns above this
  double warnpercent = 0.1;    // % of covered pixels allowed to warn
  double coverpercent = 0.01;  // % of covered pixels allowed to be drawn by one side only
};

enum class Verdict { Pass, Warning, Failure };
const char* verdict_name(Verdict v);

struct CompareResult {
  int width = 0, height = 0;
  std::size_t covered = 0;           // drawn by either side
  std::size_t covered_both = 0;
  std::size_t reference_only = 0, candidate_only = 0;
  std::size_t coverage_mismatches = 0;  // reference_only + candidate_only
  std::size_t depth_ties = 0;        // mismatches where the drawn side's depth equals the clear value within 1 ulp
  std::size_t identical = 0;         // covered_both with all channels equal
  // Why the differing pixels differ, where both images say which triangle drew each pixel
  // (Image::primitive): every pixel drawn by one side only is a coverage difference; a pixel both
  // drew with colours that differ is a depth tie when a different triangle won it, shading when
  // the same triangle gave a different colour, and unclassified without triangle ids. A shading
  // difference is "another texel or weight" (texel) when it is more than 1 LSB beyond the lighting's
  // bound and the candidate's material inputs' reads account for the rest (Image::texture_bound_lsb).
  std::size_t differ_coverage = 0, differ_depth_tie = 0, differ_shading = 0, differ_texel = 0, differ_unclassified = 0;
  std::size_t over_warn = 0, over_fail = 0, over_hardfail = 0;
  double max_allowance = 0;          // largest per-pixel bound used (LSB), 0 without one
  double max_error = 0, mean_error = 0, rms_error = 0, psnr = 0;  // LSB over covered_both channels; PSNR in dB
  int worst_x = -1, worst_y = -1, worst_channel = -1;  // y in image (top-down) rows
  std::uint8_t worst_reference[4] = {0, 0, 0, 0}, worst_candidate[4] = {0, 0, 0, 0};
  Verdict verdict = Verdict::Pass;
  double percent(std::size_t n) const { return covered ? 100.0 * double(n) / double(covered) : 0.0; }
};

struct SizeMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Compares candidate against reference. Throws SizeMismatch when the sizes differ.
// With `allowance_lsb` (one value per pixel, GL row order, as Image::error_bound_lsb), a pixel
// with bound b fails above fail + floor(b) and warns above warn + ceil(b): a model is then judged
// against its own analytic error bound instead of against identity.
CompareResult compare_images(const Image& reference, const Image& candidate, const CompareThresholds& thresholds,
                             const FrameArray<float>* allowance_lsb = nullptr);

// Why a pixel differs (CompareResult::differ_*), for the pixel at GL index `gl` whose 8-bit colours
// differ by `error_lsb` (largest channel; 0: the same): the classification compare_images counts
// and the report shows. Texel is last, so that the report's older classes keep their numbers.
enum class PixelClass : std::uint8_t { Same, Shading, DepthTie, ReferenceOnly, CandidateOnly, Unclassified, Empty, Texel };
PixelClass classify_pixel(const Image& reference, const Image& candidate, std::size_t gl, int error_lsb);
const char* pixel_class_name(PixelClass c);

// Explanatory images, 8-bit RGBA top-down, same size as the inputs.
struct DiffImages {
  std::vector<std::uint8_t> difference;  // |reference - candidate| per channel, times `scale`
  int scale = 1;
  std::vector<std::uint8_t> heat;        // per-pixel error class, see heat_color()
  std::vector<std::uint8_t> coverage;    // grey both, red reference only, green candidate only
};
DiffImages diff_images(const Image& reference, const Image& candidate, const CompareResult& result);

// The heat map's colour for an error of `lsb` (docs/ci.md). A pixel one side
// only drew is magenta; a depth tie (a different triangle won) is white, whatever its error.
void heat_color(int lsb, std::uint8_t out[3]);

}  // namespace pcphong
