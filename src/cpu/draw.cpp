#include "cpu/draw.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "cpu/sensitivity.h"
#include "cpu/shade.h"
#include "cpu/transform.h"

namespace pcphong {

template <class T>
void prepare_instance(const DrawList& list, int instance_index, InstanceVertices<T>& out) {
  const DrawItem& item = list.items[std::size_t(instance_index)];
  const MeshArrays& mesh = item.mesh;
  out.instance = instance_index;
  out.matrices = item_matrices<T>(list, item);
  out.cull = item.material.double_sided ? CullMode::None : CullMode::Back;
  out.clip.resize(mesh.positions.size());
  out.window.resize(mesh.positions.size());
  out.inside.resize(mesh.positions.size());
}

template <class T>
void transform_vertices(const DrawList& list, std::size_t begin, std::size_t end, InstanceVertices<T>& v) {
  const MeshArrays& mesh = list.items[std::size_t(v.instance)].mesh;
  for (std::size_t i = begin; i < end; ++i) {
    v.clip[i] = transform_vertex(v.matrices, mesh.positions[i], mesh.normals[i]);
    v.window[i] = to_window(v.clip[i], list.view.viewport);
    const Vec4<T>& c = v.clip[i].clip;
    v.inside[i] = outcode(c) == 0 && std::isfinite(c.x + c.y + c.z + c.w);
  }
}

template <class T>
void setup_triangles(const DrawList& list, const InstanceVertices<T>& v, std::size_t begin, std::size_t end,
                     ClipAttributes clip_mode, VaryingPlanes varyings, std::vector<SetupTriangleT<T>>& out) {
  const MeshArrays& mesh = list.items[std::size_t(v.instance)].mesh;
  const std::vector<ClipVertexT<T>>& clip = v.clip;
  const std::vector<WindowVertexT<T>>& window = v.window;
  const bool mirrored = v.matrices.mirrored;
  // Each triangle is snapped and tested first; one that survives is set up in place at the end of
  // `out` (a record of 376 bytes is written only for those: back faces and triangles with no
  // pixel centre never get one), and kept when it covers a centre.
  auto emit = [&](const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, std::uint32_t tri) {
    SnappedTriangle snapped;
    if (!snap_triangle(a, b, c, mirrored, v.cull, snapped)) return;
    SetupTriangleT<T>& t = out.emplace_back();
    t.instance = v.instance;
    t.primitive = tri;
    if (!setup_snapped(a, b, c, snapped, t, varyings)) out.pop_back();
  };
  ClipPolygonT<T> poly;
  for (std::size_t tri = begin; tri < end; ++tri) {
    const std::size_t k = tri * 3;
    const std::uint32_t i0 = mesh.indices[k], i1 = mesh.indices[k + 1], i2 = mesh.indices[k + 2];
    if (v.inside[i0] & v.inside[i1] & v.inside[i2]) {
      emit(window[i0], window[i1], window[i2], std::uint32_t(tri));
      continue;
    }
    if (!clip_triangle(clip[i0], clip[i1], clip[i2], clip_mode, poly)) continue;
    WindowVertexT<T> fan[ClipPolygonT<T>::kCapacity];
    for (int j = 0; j < poly.count; ++j) fan[j] = to_window(poly.v[j], list.view.viewport);
    // The clipper emits its fan with the provoking (last) vertex last: (p[j-1], p[j], p[0]).
    for (int j = 2; j < poly.count; ++j) emit(fan[j - 1], fan[j], fan[0], std::uint32_t(tri));
  }
}

namespace {

// The double path's t_w: paper eq. 4, as the exact model computes it, in double.
void exact_tw_double(const SpanEndT<double>& a, const SpanEndT<double>& b, const SpanPixels<double>& s, double* tw) {
  for (int i = 0; i < s.count; ++i) {
    const double t = s.tv(i), q = t * b.oow;
    tw[i] = q / ((1.0 - t) * a.oow + q);
  }
}

// One triangle's rows in [y_lo, y_hi): span ends, t_w, shading (tw: scratch of a row's length).
template <class T>
void raster_triangle(const RasterJob<T>& job, const SetupTriangleT<T>& t, int y_lo, int y_hi, T* tw, Image& frame) {
  const RowRange rows = covered_rows(t, y_lo, y_hi);
  const bool bounds = !frame.error_bound_lsb.empty();
  const PhongMaterial& material = job.items[std::size_t(t.instance)].material;
  const ShadeContext ctx{&material, &job.lights, job.ortho, material.double_sided && !t.front_facing, job.varyings,
                         job.staging};
  EdgeWalkT<T> walk;
  bool walking = false;  // the edge walk is set up at the first covered row: many small triangles have none here
  for (int y = rows.y0; y < rows.y1; ++y) {
    const PixelRange px = covered_range(t, y, job.box.x_lo, job.box.x_hi);
    if (px.x0 >= px.x1) continue;
    if (!walking) {
      walk = make_edge_walk(t);
      if (walk.degenerate) return;
      walking = true;
    }
    SpanEndT<T> a, b;
    span_ends(walk, T(y) + T(0.5), job.edges, job.model, a, b);
    if constexpr (std::is_same_v<T, float>) {
      SpanParams span = span_params(a, b, px.x0, px.x1);
      if (job.sensitivity) span.sensitivity = colour_sensitivity(a, b, material, job.lights, job.ortho);
      const FillResult used = job.model.fill(span, tw);
      const float bound = bounds ? float(std::min(255.0, used.tw_error_bound * span.sensitivity)) : 0.0f;
      shade_span(ctx, t, a, b, span, tw, px.x0, y, bound, frame);
      if (job.stats) {
        const double h = span_h(span);
        job.stats->h.push_back(float(h >= 1.0 ? h : 1.0 / h));
        job.stats->pixels.push_back(span.count);
        ++job.stats->kernel_spans[std::size_t(used.kernel)];
        job.stats->kernel_pixels[std::size_t(used.kernel)] += std::size_t(span.count);
      }
    } else {
      const double length = b.x - a.x;
      const SpanPixels<double> span{(px.x0 + 0.5) - a.x, length > 0 ? 1.0 / length : 0.0, px.x1 - px.x0};
      exact_tw_double(a, b, span, tw);
      shade_span<double>(ctx, t, a, b, span, tw, px.x0, y, 0.0f, frame);
    }
  }
}

}  // namespace

template <class T>
void bin_triangles(const std::vector<TriangleRun<T>>& runs, PixelBox box, BandBins<T>& bins) {
  const int bands = std::max(0, (box.y_hi + kBandRows - 1) / kBandRows);
  bins.bands.resize(std::size_t(bands));
  for (auto& b : bins.bands) b.clear();
  for (const TriangleRun<T>& run : runs)
    for (const SetupTriangleT<T>& t : std::span(run.first, run.count)) {
      const RowRange rows = covered_rows(t, box.y_lo, box.y_hi);
      for (int b = rows.y0 / kBandRows; b * kBandRows < rows.y1; ++b) bins.bands[std::size_t(b)].push_back(&t);
    }
}

template <class T>
void raster_band(const RasterJob<T>& job, int band, Image& frame) {
  const int y_lo = std::max(job.box.y_lo, band * kBandRows), y_hi = std::min(job.box.y_hi, (band + 1) * kBandRows);
  if (job.clear_bands)
    frame.clear(frame.index(0, std::min(frame.height, band * kBandRows)),
                frame.index(0, std::min(frame.height, (band + 1) * kBandRows)));
  thread_local std::vector<T> tw;
  tw.resize(static_cast<std::size_t>(frame.width) + 1);
  for (const SetupTriangleT<T>* t : job.bins.bands[std::size_t(band)]) raster_triangle(job, *t, y_lo, y_hi, tw.data(), frame);
  if (job.staging) shade_flush(*job.staging, frame);
}

#define PCPHONG_DRAW(T)                                                                                       \
  template void prepare_instance(const DrawList&, int, InstanceVertices<T>&);                                 \
  template void transform_vertices(const DrawList&, std::size_t, std::size_t, InstanceVertices<T>&);          \
  template void setup_triangles(const DrawList&, const InstanceVertices<T>&, std::size_t, std::size_t,        \
                                ClipAttributes, VaryingPlanes, std::vector<SetupTriangleT<T>>&);
PCPHONG_DRAW(float)
PCPHONG_DRAW(double)
#undef PCPHONG_DRAW
template void bin_triangles(const std::vector<TriangleRun<float>>&, PixelBox, BandBins<float>&);
template void bin_triangles(const std::vector<TriangleRun<double>>&, PixelBox, BandBins<double>&);
template void raster_band(const RasterJob<float>&, int, Image&);
template void raster_band(const RasterJob<double>&, int, Image&);

}  // namespace pcphong
