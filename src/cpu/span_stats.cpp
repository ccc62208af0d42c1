#include "cpu/span_stats.h"

#include <algorithm>

namespace pcphong {

void SpanStats::merge(const SpanStats& o) {
  h.insert(h.end(), o.h.begin(), o.h.end());
  pixels.insert(pixels.end(), o.pixels.begin(), o.pixels.end());
  for (int k = 0; k < kKernelCount; ++k) {
    kernel_spans[std::size_t(k)] += o.kernel_spans[std::size_t(k)];
    kernel_pixels[std::size_t(k)] += o.kernel_pixels[std::size_t(k)];
  }
}

HDistribution h_distribution(const SpanStats& s) {
  HDistribution d;
  d.spans = s.h.size();
  if (d.spans == 0) return d;
  std::vector<float> sorted = s.h;
  std::sort(sorted.begin(), sorted.end());
  auto quantile = [&](double q) { return double(sorted[std::min(sorted.size() - 1, std::size_t(q * double(sorted.size())))]); };
  d.median = quantile(0.5);
  d.p90 = quantile(0.9);
  d.p99 = quantile(0.99);
  d.max = sorted.back();
  std::size_t spans3 = 0, pixels3 = 0;
  for (std::size_t i = 0; i < s.h.size(); ++i) {
    d.pixels += std::size_t(s.pixels[i]);
    if (s.h[i] > 3.0f) {
      ++spans3;
      pixels3 += std::size_t(s.pixels[i]);
    }
  }
  d.spans_over_3 = double(spans3) / double(d.spans);
  d.pixels_over_3 = d.pixels ? double(pixels3) / double(d.pixels) : 0.0;
  return d;
}

}  // namespace pcphong
