#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace pcphong {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Warning: return "warning";
    default: return "failure";
  }
}

namespace {

int pixel_error(const std::uint8_t* a, const std::uint8_t* b, int& channel) {
  int worst = -1;
  for (int c = 0; c < 3; ++c) {
    const int d = std::abs(int(a[c]) - int(b[c]));
    if (d > worst) { worst = d; channel = c; }
  }
  return worst;
}

Verdict decide(const CompareResult& r, const CompareThresholds& t) {
  const auto over = [&](std::size_t n, double pct) { return r.percent(n) > pct; };
  if (over(r.coverage_mismatches, t.coverpercent) || over(r.over_fail, t.failpercent) || r.over_hardfail > 0)
    return Verdict::Failure;
  if (over(r.over_warn, t.warnpercent)) return Verdict::Warning;
  if (r.covered == 0) return Verdict::Warning;  // nothing was drawn, so nothing was compared
  return Verdict::Pass;
}

}  // namespace

PixelClass classify_pixel(const Image& ref, const Image& cand, std::size_t gl, int error_lsb) {
  const bool ca = ref.covered[gl], cb = cand.covered[gl];
  if (!ca && !cb) return PixelClass::Empty;
  if (ca != cb) return ca ? PixelClass::ReferenceOnly : PixelClass::CandidateOnly;
  if (error_lsb <= 0) return PixelClass::Same;
  if (ref.primitive.empty() || cand.primitive.empty()) return PixelClass::Unclassified;
  if (ref.primitive[gl] != cand.primitive[gl]) return PixelClass::DepthTie;
  if (!cand.texture_bound_lsb.empty() && !cand.error_bound_lsb.empty()) {
    const float texture = cand.texture_bound_lsb[gl], lighting = cand.error_bound_lsb[gl] - texture;
    if (texture > 0.0f && float(error_lsb) > 1.0f + std::floor(lighting)) return PixelClass::Texel;
  }
  return PixelClass::Shading;
}

const char* pixel_class_name(PixelClass c) {
  static const char* names[] = {"same", "shading", "depth tie", "drawn by Mesa only", "drawn by the CPU only",
                                "unclassified", "empty", "another texel or weight"};
  return names[int(c)];
}

CompareResult compare_images(const Image& ref, const Image& cand, const CompareThresholds& t,
                             const FrameArray<float>* allowance) {
  if (ref.width != cand.width || ref.height != cand.height)
    throw SizeMismatch("image sizes differ: " + std::to_string(ref.width) + "x" + std::to_string(ref.height) + " and " +
                       std::to_string(cand.width) + "x" + std::to_string(cand.height));
  CompareResult r;
  r.width = ref.width;
  r.height = ref.height;
  const std::vector<std::uint8_t> a = to_rgba8_top_down(ref), b = to_rgba8_top_down(cand);
  double sum = 0, sum2 = 0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const std::size_t gl = ref.index(x, r.height - 1 - y);  // GL row of top-down row y
      const std::size_t i = (std::size_t(y) * r.width + x) * 4;
      const bool ca = ref.covered[gl], cb = cand.covered[gl];
      if (!ca && !cb) continue;
      ++r.covered;
      if (ca != cb) {
        ++(ca ? r.reference_only : r.candidate_only);
        const float d = ca ? ref.depth[gl] : cand.depth[gl];
        if (std::nextafter(d, 2.0f) >= 1.0f) ++r.depth_ties;
        continue;
      }
      ++r.covered_both;
      int channel = 0;
      const int e = pixel_error(&a[i], &b[i], channel);
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(int(a[i + c]) - int(b[i + c]));
        sum += d;
        sum2 += d * d;
      }
      // A float bound b allows ceil(b) after 8-bit rounding; the fail threshold already carries one
      // LSB of rounding allowance, so it takes floor(b).
      const double bound = allowance ? double((*allowance)[gl]) : 0.0;
      r.max_allowance = std::max(r.max_allowance, bound);
      switch (classify_pixel(ref, cand, gl, e)) {
        case PixelClass::Same: ++r.identical; break;
        case PixelClass::Shading: ++r.differ_shading; break;
        case PixelClass::Texel: ++r.differ_texel; break;
        case PixelClass::DepthTie: ++r.differ_depth_tie; break;
        default: ++r.differ_unclassified; break;
      }
      if (e > t.warn + std::ceil(bound)) ++r.over_warn;
      if (e > t.fail + std::floor(bound)) ++r.over_fail;
      if (e > t.hardfail) ++r.over_hardfail;
      if (e > r.max_error) {
        r.max_error = e;
        r.worst_x = x;
        r.worst_y = y;
        r.worst_channel = channel;
        std::copy(&a[i], &a[i] + 4, r.worst_reference);
        std::copy(&b[i], &b[i] + 4, r.worst_candidate);
      }
    }
  }
  r.coverage_mismatches = r.reference_only + r.candidate_only;
  r.differ_coverage = r.coverage_mismatches;
  const double n = 3.0 * double(r.covered_both);
  r.mean_error = n > 0 ? sum / n : 0.0;
  r.rms_error = n > 0 ? std::sqrt(sum2 / n) : 0.0;
  r.psnr = r.rms_error > 0 ? 20.0 * std::log10(255.0 / r.rms_error) : std::numeric_limits<double>::infinity();
  r.verdict = decide(r, t);
  return r;
}

void heat_color(int lsb, std::uint8_t out[3]) {
  // 0 black; 1 blue; 2 cyan; 3-4 green; 5-8 yellow; 9-32 orange; above 32 red.
  static const std::uint8_t ramp[7][3] = {{0, 0, 0}, {40, 60, 255}, {0, 220, 255}, {0, 200, 0},
                                          {255, 230, 0}, {255, 130, 0}, {255, 0, 0}};
  const int k = lsb <= 0 ? 0 : lsb == 1 ? 1 : lsb == 2 ? 2 : lsb <= 4 ? 3 : lsb <= 8 ? 4 : lsb <= 32 ? 5 : 6;
  std::copy(ramp[k], ramp[k] + 3, out);
}

DiffImages diff_images(const Image& ref, const Image& cand, const CompareResult& r) {
  DiffImages d;
  const std::vector<std::uint8_t> a = to_rgba8_top_down(ref), b = to_rgba8_top_down(cand);
  d.scale = std::max(1, int(255.0 / std::max(1.0, r.max_error)));
  const std::size_t n = std::size_t(r.width) * r.height;
  d.difference.assign(n * 4, 0);
  d.heat.assign(n * 4, 0);
  d.coverage.assign(n * 4, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t i = p * 4;
    const std::size_t gl = ref.index(int(p % std::size_t(r.width)), r.height - 1 - int(p / std::size_t(r.width)));
    const bool ca = ref.covered[gl], cb = cand.covered[gl];
    d.difference[i + 3] = d.heat[i + 3] = d.coverage[i + 3] = 255;
    if (ca && cb) {
      int channel = 0;
      const int e = pixel_error(&a[i], &b[i], channel);
      if (classify_pixel(ref, cand, gl, e > 0) == PixelClass::DepthTie) std::fill(&d.heat[i], &d.heat[i] + 3, std::uint8_t(255));
      else heat_color(e, &d.heat[i]);
      for (int c = 0; c < 3; ++c) d.difference[i + c] = std::uint8_t(std::min(255, std::abs(int(a[i + c]) - int(b[i + c])) * d.scale));
      d.coverage[i] = d.coverage[i + 1] = d.coverage[i + 2] = 90;
    } else if (ca) {
      d.coverage[i] = 255;
      d.heat[i] = 255; d.heat[i + 2] = 255;  // magenta: drawn by one side only
    } else if (cb) {
      d.coverage[i + 1] = 255;
      d.heat[i] = 255; d.heat[i + 2] = 255;
    }
  }
  return d;
}

}  // namespace pcphong
