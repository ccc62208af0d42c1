// What the CPU renderer can report about the spans it drew: the distribution of the span ratio
// h and which computation each model gave each span.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "cpu/models/tw_model.h"

namespace pcphong {

// One per drawing thread, each on cache lines of its own (every span writes the vectors' ends and
// the counts; see the set-up buffers in cpu_renderer.cpp for what sharing a line cost).
struct alignas(64) SpanStats {
  std::vector<float> h;       // max(Z_B / Z_A, Z_A / Z_B) of every span drawn
  std::vector<int> pixels;    // its pixel count (before the depth test)
  std::array<std::size_t, kKernelCount> kernel_spans{}, kernel_pixels{};
  void merge(const SpanStats& other);
};

struct HDistribution {
  std::size_t spans = 0, pixels = 0;
  double median = 1, p90 = 1, p99 = 1, max = 1;
  double spans_over_3 = 0, pixels_over_3 = 0;  // shares in [0, 1]
};
HDistribution h_distribution(const SpanStats& s);

}  // namespace pcphong
