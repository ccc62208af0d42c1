#include "cpu/draw.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "cpu/sensitivity.h"
#include "cpu/shade.h"
#include "cpu/shade_wide.h"

namespace pcphong {

namespace {

// The double path's t_w: paper eq. 4, as the exact model computes it, in double.
void exact_tw_double(const SpanEndT<double>& a, const SpanEndT<double>& b, const SpanPixels<double>& s, double* tw) {
  for (int i = 0; i < s.count; ++i) {
    const double t = s.tv(i), q = t * b.oow;
    tw[i] = q / ((1.0 - t) * a.oow + q);
  }
}

// A covered row of a triangle, with its span's ends.
template <class T>
struct RowSpan {
  int y;
  PixelRange px;
  SpanEndT<T> a, b;
};

// The covered rows of t in [y_lo, y_hi) (at most kBandRows) with their span ends, into `out`;
// returns how many. All rows' ends are found before any is shaded: the ends' divisions of
// successive rows are independent and overlap in the processor, where interleaved with shading
// each row's waited for the previous row's pixels (spans of a few pixels: 'spheres', Suzanne).
template <class T>
int row_spans(const RasterJob<T>& job, const SetupTriangleT<T>& t, int y_lo, int y_hi, RowSpan<T>* out) {
  const RowRange rows = covered_rows(t, y_lo, y_hi);
  int n = 0;
  for (int y = rows.y0; y < rows.y1; ++y) {
    const PixelRange px = covered_range(t, y, job.box.x_lo, job.box.x_hi);
    if (px.x0 < px.x1) {  // the ends are written below (not value-initialised here first)
      out[n].y = y;
      out[n++].px = px;
    }
  }
  if (n == 0) return 0;  // many small triangles cover no pixel in this band: no edge walk for them
  const EdgeWalkT<T> walk = make_edge_walk(t);
  if (walk.degenerate) return 0;
  for (int i = 0; i < n; ++i) span_ends(walk, T(out[i].y) + T(0.5), job.edges, job.model, out[i].a, out[i].b);
  return n;
}

// Scratch of the thread drawing a band: one row's t_w, a band's rows, a span's polynomial.
template <class T>
struct BandScratch {
  std::vector<T> tw;
  std::vector<RowSpan<T>> spans = std::vector<RowSpan<T>>(kBandRows);
  SpanPolynomial poly;  // the span's, when the shade stage evaluates the model's polynomial
};

// One triangle's rows in [y_lo, y_hi): span ends, t_w, shading.
template <class T>
void raster_triangle(const RasterJob<T>& job, const SetupTriangleT<T>& t, int y_lo, int y_hi, BandScratch<T>& scratch,
                     Image& frame) {
  T* tw = scratch.tw.data();
  RowSpan<T>* spans = scratch.spans.data();
  const int n = row_spans(job, t, y_lo, y_hi, spans);
  if (n == 0) return;
  const bool bounds = !frame.error_bound_lsb.empty();
  const PhongMaterial& material = job.items[std::size_t(t.instance)].material;
  const ShadeContext ctx{&material, &job.lights, job.ortho, material.double_sided && !t.front_facing, job.varyings,
                         job.inline_tw, job.staging};
  for (const RowSpan<T>& row : std::span(spans, std::size_t(n))) {
    const SpanEndT<T>& a = row.a;
    const SpanEndT<T>& b = row.b;
    if constexpr (std::is_same_v<T, float>) {
      SpanParams span = span_params(a, b, row.px.x0, row.px.x1);
      // Taken from the values just computed, before `span` goes by reference to the model: read
      // back from it, two of its 4-byte fields came as one 8-byte load that waited on their stores
      // (perf, Duck: a third of this loop's own time).
      SpanPixels<float> pixels{span.offset0, span.inv_length, span.count};
      if (job.sensitivity) span.sensitivity = colour_sensitivity(a, b, material, job.lights, job.ortho);
      FillResult used{};
      if (job.inline_tw == InlineTw::None) used = job.model.fill(span, tw);
      else if (job.inline_tw == InlineTw::Polynomial && job.model.span_polynomial(span, scratch.poly, tw))
        pixels.poly = &scratch.poly;
      const float bound = bounds ? float(std::min(255.0, used.tw_error_bound * span.sensitivity)) : 0.0f;
      shade_span_float(ctx, t, a, b, pixels, tw, row.px.x0, row.y, bound, frame);
      if (job.stats) {
        const double h = span_h(span);
        job.stats->h.push_back(float(h >= 1.0 ? h : 1.0 / h));
        job.stats->pixels.push_back(span.count);
        ++job.stats->kernel_spans[std::size_t(used.kernel)];
        job.stats->kernel_pixels[std::size_t(used.kernel)] += std::size_t(span.count);
      }
    } else {
      const double length = b.x - a.x;
      const SpanPixels<double> span{(row.px.x0 + 0.5) - a.x, length > 0 ? 1.0 / length : 0.0, row.px.x1 - row.px.x0};
      exact_tw_double(a, b, span, tw);
      shade_span<double>(ctx, t, a, b, span, tw, row.px.x0, row.y, 0.0f, frame);
    }
  }
}

template <class T>
void clear_pixels(const RasterJob<T>& job, Image& frame, std::size_t begin, std::size_t end) {
  if (job.staging && job.staging->clear) job.staging->clear(frame, begin, end);
  else frame.clear(begin, end);
}

// Band `band`: cleared first with clear_bands, then its triangles in order. Each line of a cold
// frame must come from memory before it can be written, and a loop of stores waits for every one:
// the clear was a third of Duck's one-thread frame in `pcphong bench` (0.8-0.9 ms of 2.4, against
// 0.3 ms when the frame is in cache). So while a band is drawn, the lines of `next` (the band this
// thread clears next) are prefetched, a share after each triangle, and that memory's latency
// overlaps shading instead of stalling the next clear.
template <class T>
void raster_band(const RasterJob<T>& job, int band, int next, Image& frame) {
  const int y_lo = std::max(job.box.y_lo, band * kBandRows), y_hi = std::min(job.box.y_hi, (band + 1) * kBandRows);
  const auto rows = [&](int b) { return frame.index(0, std::min(frame.height, b * kBandRows)); };
  if (job.clear_bands) clear_pixels(job, frame, rows(band), rows(band + 1));
  thread_local BandScratch<T> scratch;
  scratch.tw.resize(static_cast<std::size_t>(frame.width) + 1);
  const auto& triangles = job.bins.bands[std::size_t(band)];
  // The next band's lines of 8-bit colour and of depth (as many of each: 4 bytes a pixel), `step`
  // after each triangle. Written out in this loop: in a helper function of prefetches alone, GCC 12
  // finds the function changes nothing and drops its calls (the assembly, -O1 and above).
  const bool prefetch = job.clear_bands && frame.format == ColourFormat::Unorm8 && !triangles.empty();
  const std::size_t lines = prefetch ? (rows(next + 1) - rows(next)) * sizeof(Rgba8) / 64 : 0;
  const std::size_t step = lines ? (lines + triangles.size() - 1) / triangles.size() : 0;
  const char* colour = prefetch ? reinterpret_cast<const char*>(frame.rgba8.data() + rows(next)) : nullptr;
  const char* depth = prefetch ? reinterpret_cast<const char*>(frame.depth.data() + rows(next)) : nullptr;
  std::size_t fetched = 0;
  for (const SetupTriangleT<T>* t : triangles) {
    raster_triangle(job, *t, y_lo, y_hi, scratch, frame);
    for (const std::size_t to = std::min(lines, fetched + step); fetched < to; ++fetched) {
      __builtin_prefetch(colour + 64 * fetched, 1, 3);
      __builtin_prefetch(depth + 64 * fetched, 1, 3);
    }
  }
  if (job.staging) shade_flush(*job.staging, frame);
}

}  // namespace

template <class T>
void bin_triangles(std::span<const SetupTriangleT<T>> triangles, PixelBox box, const RowShare& share, BandBins<T>& bins) {
  const int bands = std::max(0, (box.y_hi + kBandRows - 1) / kBandRows);
  bins.bands.resize(std::size_t(bands));
  for (auto& b : bins.bands) b.clear();
  for (const SetupTriangleT<T>& t : triangles) {
    const RowRange rows = covered_rows(t, box.y_lo, box.y_hi);
    for (int b = rows.y0 / kBandRows; b * kBandRows < rows.y1; ++b)
      if (share.owns(b)) bins.bands[std::size_t(b)].push_back(&t);
  }
}

template <class T>
void raster_bands(const RasterJob<T>& job, const RowShare& share, Image& frame) {
  for (int band = share.offset, bands = int(job.bins.bands.size()); band < bands; band += share.stride)
    if (job.clear_bands || !job.bins.bands[std::size_t(band)].empty()) raster_band(job, band, band + share.stride, frame);
}

template void bin_triangles(std::span<const SetupTriangleT<float>>, PixelBox, const RowShare&, BandBins<float>&);
template void bin_triangles(std::span<const SetupTriangleT<double>>, PixelBox, const RowShare&, BandBins<double>&);
template void raster_bands(const RasterJob<float>&, const RowShare&, Image&);
template void raster_bands(const RasterJob<double>&, const RowShare&, Image&);

}  // namespace pcphong
