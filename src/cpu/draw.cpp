#include "cpu/draw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "cpu/sensitivity.h"
#include "cpu/shade.h"
#include "cpu/shade_inputs.h"
#include "cpu/shade_inputs_batch.h"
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

// A span's ratio h and its model's kernel, for `trade` and `info` (span_stats.h).
void record_span(SpanStats& stats, const SpanParams& span, const FillResult& used) {
  const double h = span_h(span);
  stats.h.push_back(float(h >= 1.0 ? h : 1.0 / h));
  stats.pixels.push_back(span.count);
  ++stats.kernel_spans[std::size_t(used.kernel)];
  stats.kernel_pixels[std::size_t(used.kernel)] += std::size_t(span.count);
}

// The covered rows of t in [y_lo, y_hi) (at most kBandRows) into `out`, their ends not yet found;
// returns how many.
template <class T>
int covered_row_spans(const RasterJob<T>& job, const SetupTriangleT<T>& t, int y_lo, int y_hi, RowSpan<T>* out) {
  const RowRange rows = covered_rows(t, y_lo, y_hi);
  int n = 0;
  auto keep = [&](int y, PixelRange px) {
    if (px.x0 < px.x1) {  // the ends are written below (not value-initialised here first)
      out[n].y = y;
      out[n++].px = px;
    }
  };
  if (rows.y1 - rows.y0 >= 3) {
    RowCoverage coverage(t, rows.y0);
    for (int y = rows.y0; y < rows.y1; ++y) keep(y, coverage.next(job.box.x_lo, job.box.x_hi));
  } else {
    for (int y = rows.y0; y < rows.y1; ++y) keep(y, covered_range(t, y, job.box.x_lo, job.box.x_hi));
  }
  return n;
}

// The span ends of the n rows covered_row_spans found. All rows' ends are found before any is
// shaded: the ends' divisions of successive rows are independent and overlap in the processor,
// where interleaved with shading each row's waited for the previous row's pixels (spans of a few
// pixels: 'spheres', Suzanne).
template <class T>
void add_span_ends(const RasterJob<T>& job, const EdgeWalkT<T>& walk, RowSpan<T>* out, int n) {
  for (int i = 0; i < n; ++i) span_ends(walk, T(out[i].y) + T(0.5), job.edges, job.model, out[i].a, out[i].b);
}

// Scratch of the thread drawing a band: one row's t_w, a band's rows, a span's polynomial.
template <class T>
struct BandScratch {
  std::vector<T> tw;
  std::vector<RowSpan<T>> spans = std::vector<RowSpan<T>>(kBandRows);
  SpanPolynomial poly;  // the span's, when the shade stage evaluates the model's polynomial
  // What a draw with material inputs reads and its largest coefficients, found at its first
  // triangle and kept for the next ones of the same draw (raster_inputs_triangle): found for
  // every triangle, they were 1.5 % of a Duck frame (perf). Forgotten at each band's start.
  const DrawItem* inputs_item = nullptr;
  UsedVaryings used;
  PhongMaterial largest;
};

// Whether a triangle with material inputs has its rows' span ends found with their inputs', row by
// row (span_ends_with_inputs), instead of all rows' first (add_span_ends).
template <class T>
bool ends_with_inputs(const RasterJob<T>& job) {
  return std::is_same_v<T, float> && job.varyings == VaryingPlanes::None && job.edges != EdgeMode::Model;
}

// A small triangle of a draw with material inputs whose t_w is inline (stage_deferred_rows): its
// rows' ends, their inputs' and t_w's parameters a lane a row (WideMaterialRowEnds: the values
// raster_inputs_triangle finds row by row), then its pixels staged together.
inline void raster_inputs_rows(const RasterJob<float>& job, const SetupTriangle& t, const EdgeWalk& walk,
                               const ShadeContext& ctx, InputSpan<float>& in, RowSpan<float>* spans, int n, Image& frame) {
  const UsedVaryings& used = *in.used;
  job.staging->material_row_ends(walk, job.edges, t, *in.triangle, used.k, used.count, spans, n, frame,
                                 job.staging->material_row_table);
  stage_deferred_rows(ctx, t, in, spans, frame);
  shade_inputs_end_triangle(ctx, t, in, frame);
}

// A triangle of a draw with material inputs (shade_inputs.h): its rows' input span ends, the
// model's t_w from fill() (or none, from planes), each pixel shaded by the scalar code. Pixels of
// earlier triangles that the wide kernel holds back are written first, so that colours still land
// in scene order (ShadeStaging). The bound: the lighting's from t_w, as raster_triangle's, for
// the largest coefficients the inputs can give (largest_coefficients), plus the inputs' terms
// (shade_inputs.h).
template <class T>
void raster_inputs_triangle(const RasterJob<T>& job, const SetupTriangleT<T>& t, RowSpan<T>* spans, int n,
                            BandScratch<T>& scratch, Image& frame) {
  if (job.staging) shade_flush(*job.staging, frame);
  const DrawItem& item = job.items[std::size_t(t.instance)];
  ShadeContext ctx{&item.material, &job.lights, job.ortho, item.material.double_sided && !t.front_facing, job.varyings};
  ctx.rate = job.rate;
  ctx.lit_vertices = job.lit_vertices;
  const EdgeWalkT<T> walk = make_edge_walk(t);
  // The lighting's bound holds for every coefficient the pixels can take. The varyings its pixels
  // read (of the draw's inputs and of job.lit_vertices alone) are interpolated alone to the span
  // ends; with bounds every one (their colour term takes the change of all of them).
  if (scratch.inputs_item != &item) {
    scratch.inputs_item = &item;
    scratch.largest = largest_coefficients(item.material_inputs, item.material);
    // A colour of all-white vertices is 1 at every pixel of a span model (UsedVaryings::colour),
    // but for a screen-linear one, whose clipper gives NaN inputs to some vertices it makes, as
    // llvmpipe's noperspective clipping does (clip.cpp), and the planes' models (llvmpipe's plane
    // of a constant need not give 1 exactly).
    const bool colour_is_one =
        item.white_vertices && job.edges != EdgeMode::ScreenLinear && job.varyings == VaryingPlanes::None;
    scratch.used = used_varyings(ctx, item.material_inputs, item.textures, colour_is_one);
  }
  const PhongMaterial& largest = scratch.largest;
  const UsedVaryings& used = scratch.used;
  InputSpan<T> in{&item.material_inputs, item.textures, &job.inputs[t.inputs], {}, {}, job.edges != EdgeMode::ScreenLinear,
                  0.0f, &largest, job.staging};
  const bool bounds = !frame.error_bound_lsb.empty();
  T* tw = scratch.tw.data();
  const UsedVaryings& ends = bounds ? every_varying() : used;
  in.used = &used;
  if constexpr (std::is_same_v<T, float>) {
    shade_inputs_begin_triangle(ctx, in, frame);
    // The deferred reads compute an exact or linear t_w themselves, a vector at a time: no fill().
    // Not under rate:N, whose coarse spans light their points from tw.
    const bool inline_tw = job.inline_tw == InlineTw::Exact || job.inline_tw == InlineTw::Linear;
    const bool deferred = inline_tw && draws_deferred(in, frame);
    if (deferred && job.rate <= 1) in.inline_tw = job.inline_tw;
    // A small triangle is staged whole; under rate:N too, whose rows are then all shorter than its
    // coarse spans (rows_longest): each pixel lit by itself, at exact's t_w, computed inline.
    if (deferred && job.staging->material_rows && ends_with_inputs(job) && !ctx.lit_vertices &&
        rows_together(spans, n, job.staging->rows_lanes, job.staging->rows_longest)) {
      in.inline_tw = job.inline_tw;
      return raster_inputs_rows(job, t, walk, ctx, in, spans, n, frame);
    }
  }
  for (RowSpan<T>& row : std::span(spans, std::size_t(n))) {
    const int count = row.px.x1 - row.px.x0;
    float bound = 0.0f;
    if (job.varyings == VaryingPlanes::None) {
      if (ends_with_inputs(job)) {
        if constexpr (std::is_same_v<T, float>)
          span_ends_with_inputs(walk, t, *in.triangle, T(row.y) + T(0.5), job.edges, ends.k, ends.count, row.a, row.b, in.a, in.b);
      } else {
        input_span_ends(walk, t, *in.triangle, T(row.y) + T(0.5), job.edges, job.model, ends.k, ends.count, in.a, in.b);
      }
      if constexpr (std::is_same_v<T, float>) {
        SpanParams span = span_params(row.a, row.b, row.px.x0, row.px.x1);
        in.offset0 = span.offset0, in.inv_length = span.inv_length;  // read where t_w is inline
        if (in.inline_tw == InlineTw::None) {
          if (bounds) span.sensitivity = colour_sensitivity(row.a, row.b, largest, job.lights, job.ortho);
          const FillResult used = job.model.fill(span, tw);
          in.tw_error = float(used.tw_error_bound);
          if (bounds) bound = float(std::min(255.0, used.tw_error_bound * span.sensitivity));
          if (job.stats) record_span(*job.stats, span, used);
        }
      } else {
        const double length = row.b.x - row.a.x;
        exact_tw_double(row.a, row.b, SpanPixels<double>{(row.px.x0 + 0.5) - row.a.x, length > 0 ? 1.0 / length : 0.0, count}, tw);
      }
    }
    shade_inputs_span(ctx, t, row.a, row.b, in, tw, row.px.x0, count, row.y, bound, frame);
  }
  if constexpr (std::is_same_v<T, float>) shade_inputs_end_triangle(ctx, t, in, frame);
}

// One triangle's rows in [y_lo, y_hi): span ends, t_w, shading. Always inlined into its one
// caller: once it held the rows kernel's branch GCC left it out of line, and the call per
// triangle made MetalRoughSpheresNoTextures' frame (1 M triangles) 6 % slower.
template <class T>
[[gnu::always_inline]] inline void raster_triangle(const RasterJob<T>& job, const SetupTriangleT<T>& t, int y_lo, int y_hi, BandScratch<T>& scratch,
                     Image& frame) {
  T* tw = scratch.tw.data();
  RowSpan<T>* spans = scratch.spans.data();
  const int n = covered_row_spans(job, t, y_lo, y_hi, spans);
  if (n == 0) return;  // many small triangles cover no pixel in this band: no edge walk for them
  const EdgeWalkT<T> walk = make_edge_walk(t);
  if (walk.degenerate) return;
  const bool inputs = job.inputs && job.items[std::size_t(t.instance)].inputs;
  // A triangle of short spans has its rows' ends found and its pixels shaded a vector at a time
  // (WideRowsKernel); others' ends are found here, at once (after the flush below, MetalRough's
  // frame of 1 M triangles took 6 % longer).
  bool together = false;
  if constexpr (std::is_same_v<T, float>)
    together = !inputs && job.staging && job.staging->rows_kernel && job.edges != EdgeMode::Model &&
               rows_together(spans, n, job.staging->rows_lanes, job.staging->rows_longest);
  if (!together && !(inputs && ends_with_inputs(job))) add_span_ends(job, walk, spans, n);
  if (inputs) return raster_inputs_triangle(job, t, spans, n, scratch, frame);
  if constexpr (std::is_same_v<T, float>)
    if (job.staging) shade_inputs_flush_pending(*job.staging, frame);  // a textured draw's waiting pixels first
  const bool bounds = !frame.error_bound_lsb.empty();
  const PhongMaterial& material = job.items[std::size_t(t.instance)].material;
  const ShadeContext ctx{&material, &job.lights, job.ortho, material.double_sided && !t.front_facing, job.varyings,
                         job.inline_tw, job.staging, job.lit_vertices, job.rate,
                         job.chord_tolerance};
  if constexpr (std::is_same_v<T, float>)
    if (together) return job.staging->rows_kernel(ctx, t, walk, job.edges, spans, n, frame);
  float triangle_sens = -1.0f;  // not yet computed
  for (const RowSpan<T>& row : std::span(spans, std::size_t(n))) {
    const SpanEndT<T>& a = row.a;
    const SpanEndT<T>& b = row.b;
    if constexpr (std::is_same_v<T, float>) {
      SpanParams span = span_params(a, b, row.px.x0, row.px.x1);
      // Taken from the values just computed, before `span` goes by reference to the model: read
      // back from it, two of its 4-byte fields came as one 8-byte load that waited on their stores
      // (perf, Duck: a third of this loop's own time).
      SpanPixels<float> pixels{span.offset0, span.inv_length, span.count};
      // For the bounds: a short span takes its triangle's sensitivity, computed once
      // (sensitivity.h); a long one its own.
      if (bounds) {
        if (span.count >= kCoarseFrom) {
          span.sensitivity = colour_sensitivity(a, b, material, job.lights, job.ortho);
        } else {
          if (triangle_sens < 0.0f) triangle_sens = triangle_sensitivity(t.v, material, job.lights, job.ortho);
          span.sensitivity = triangle_sens;
        }
      }
      FillResult used{};
      if (job.inline_tw == InlineTw::None) used = job.model.fill(span, tw);
      else if (job.inline_tw == InlineTw::Polynomial && job.model.span_polynomial(span, scratch.poly, tw))
        pixels.poly = &scratch.poly;
      const float bound = bounds ? float(std::min(255.0, used.tw_error_bound * span.sensitivity)) : 0.0f;
      shade_span_float(ctx, t, a, b, pixels, tw, row.px.x0, row.y, bound, frame);
      if (job.stats) record_span(*job.stats, span, used);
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

// Columns [x0, x1) of a band that its triangles may draw: their window x, a pixel wider each side
// (a covered centre lies within the snapped triangle, within 1/256 px of the float one); empty
// when no triangle lies in the band.
struct Columns {
  int x0 = 0, x1 = 0;
};

template <class T>
Columns band_columns(const std::vector<const SetupTriangleT<T>*>& triangles, int width) {
  if (triangles.empty()) return {};
  T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
  for (const SetupTriangleT<T>* t : triangles)
    for (const WindowVertexT<T>& v : t->v) {
      lo = std::min(lo, v.x);
      hi = std::max(hi, v.x);
    }
  return {int(std::clamp<T>(std::floor(lo) - 1, 0, T(width))), int(std::clamp<T>(std::ceil(hi) + 2, 0, T(width)))};
}

// Clears band `band`'s rows. A line of a cold frame must be read from memory before a store can
// write it; where the band's triangles will not draw, nothing reads it again this frame, and
// non-temporal stores write it without that read (a cold 1080p clear 1.53 -> 0.68 ms, this Zen 3,
// 2026-12-19). The columns its triangles may draw are cleared through the cache, for them.
template <class T>
void clear_band(const RasterJob<T>& job, Image& frame, int band, Columns columns) {
  const int y0 = band * kBandRows, y1 = std::min(frame.height, (band + 1) * kBandRows);
  const WideClear stream = job.staging && frame.format == ColourFormat::Unorm8 ? job.staging->clear_stream : nullptr;
  if (!stream) return clear_pixels(job, frame, frame.index(0, y0), frame.index(0, y1));
  if (columns.x0 >= columns.x1) return stream(frame, frame.index(0, y0), frame.index(0, y1));
  for (int y = y0; y < y1; ++y) {
    const std::size_t row = frame.index(0, y);
    if (columns.x0 > 0) stream(frame, row, row + std::size_t(columns.x0));
    clear_pixels(job, frame, row + std::size_t(columns.x0), row + std::size_t(columns.x1));
    if (columns.x1 < frame.width) stream(frame, row + std::size_t(columns.x1), row + std::size_t(frame.width));
  }
}

// Band `band`: cleared first with clear_bands, then its triangles in order. Each line of a cold
// frame must come from memory before it can be written, and a loop of stores waits for every one:
// the clear was a third of Duck's one-thread frame in `pcphong bench` (0.8-0.9 ms of 2.4, against
// 0.3 ms when the frame is in cache). So while a band is drawn, the lines of `next` (the band this
// thread clears next) that its triangles may draw are prefetched, a share after each triangle,
// and that memory's latency overlaps shading instead of stalling the next clear.
template <class T>
void raster_band(const RasterJob<T>& job, int band, Columns columns, int next, Columns next_columns, Image& frame) {
  const int y_lo = std::max(job.box.y_lo, band * kBandRows), y_hi = std::min(job.box.y_hi, (band + 1) * kBandRows);
  if (job.clear_bands) clear_band(job, frame, band, columns);
  thread_local BandScratch<T> scratch;
  scratch.tw.resize(static_cast<std::size_t>(frame.width) + 1 + 16);  // and a vector's room (MaterialVaryings)
  scratch.inputs_item = nullptr;  // a draw's reads are found again for each band (another frame's draw may sit at the same address)
  const auto& triangles = job.bins.bands[std::size_t(band)];
  // The next band's lines of 8-bit colour and of depth (as many of each: 4 bytes a pixel) in its
  // columns, `step` after each triangle. Written out in this loop: in a helper function of
  // prefetches alone, GCC 12 finds the function changes nothing and drops its calls (the assembly,
  // -O1 and above).
  const int next_y0 = std::min(frame.height, next * kBandRows), next_y1 = std::min(frame.height, (next + 1) * kBandRows);
  const bool prefetch = job.clear_bands && frame.format == ColourFormat::Unorm8 && !triangles.empty() &&
                        next_columns.x0 < next_columns.x1 && next_y0 < next_y1;
  const std::size_t per_row = prefetch ? std::size_t(next_columns.x1 - next_columns.x0 + 15) / 16 : 0;
  const std::size_t lines = per_row * std::size_t(next_y1 - next_y0);
  const std::size_t step = lines ? (lines + triangles.size() - 1) / triangles.size() : 0;
  std::size_t fetched = 0;
  for (const SetupTriangleT<T>* t : triangles) {
    raster_triangle(job, *t, y_lo, y_hi, scratch, frame);
    for (const std::size_t to = std::min(lines, fetched + step); fetched < to; ++fetched) {
      const std::size_t at = frame.index(next_columns.x0, next_y0 + int(fetched / per_row)) + 16 * (fetched % per_row);
      __builtin_prefetch(frame.rgba8.data() + at, 1, 3);
      __builtin_prefetch(frame.depth.data() + at, 1, 3);
    }
  }
  if constexpr (std::is_same_v<T, float>)
    if (job.staging) shade_inputs_flush_pending(*job.staging, frame);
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
  const int bands = int(job.bins.bands.size());
  // The band this thread draws after `band` (-1: its first), or `bands` when there is none. A
  // queued band is claimed one ahead, for its prefetch (raster_band).
  auto following = [&](int band) {
    if (job.band_queue) return std::min(bands, job.band_queue->fetch_add(1, std::memory_order_relaxed));
    for (++band; band < bands && !share.owns(band);) ++band;
    return band;
  };
  auto columns = [&](int band) {
    return job.clear_bands && band < bands ? band_columns(job.bins.bands[std::size_t(band)], frame.width) : Columns{};
  };
  int band = following(-1);
  Columns here = columns(band);
  while (band < bands) {
    const int next = following(band);
    const Columns next_columns = columns(next);
    if (job.clear_bands || !job.bins.bands[std::size_t(band)].empty())
      raster_band(job, band, here, next, next_columns, frame);
    band = next;
    here = next_columns;
  }
}

template void bin_triangles(std::span<const SetupTriangleT<float>>, PixelBox, const RowShare&, BandBins<float>&);
template void bin_triangles(std::span<const SetupTriangleT<double>>, PixelBox, const RowShare&, BandBins<double>&);
template void raster_bands(const RasterJob<float>&, const RowShare&, Image&);
template void raster_bands(const RasterJob<double>&, const RowShare&, Image&);

}  // namespace pcphong
