// The CPU pipeline's two passes over a draw, templated on the scalar type: setup (transform ->
// clip -> setup for every triangle of an instance) and raster (spans -> t_w -> shade for the rows
// one thread owns). cpu_renderer.cpp runs them; float is the renderer, double the reference path.
// Each is defined beside its stage: prepare_instance and transform_vertices in transform.cpp,
// setup_triangles in setup.cpp (where the per-triangle set-up inlines into its loop), the raster
// pass in draw.cpp.
#pragma once
#include <atomic>
#include <span>
#include <vector>

#include "core/image.h"
#include "core/lighting.h"
#include "cpu/draw_list.h"
#include "cpu/clip.h"
#include "cpu/models/tw_model.h"
#include "cpu/raster.h"
#include "cpu/setup.h"
#include "cpu/shade_wide.h"
#include "cpu/span_stats.h"

namespace pcphong {

// One instance's vertices after the vertex shader and the viewport transform (stage 1), with what
// set-up needs of its draw.
template <class T>
struct InstanceVertices {
  int instance = 0;
  DrawMatricesT<T> matrices;
  CullMode cull = CullMode::Back;
  // Window positions, not clip ones: only the triangles that need clipping use those, and they are
  // computed again for them (transform_vertex is a pure function of the vertex). Storing them for
  // every vertex doubled what the vertex loop wrote (44 more bytes a vertex).
  std::vector<WindowVertexT<T>> window;
  // 1 where the vertex is finite and inside every clip plane: a triangle of three such vertices
  // needs no clipping. Found once per vertex, not once per triangle that shares it.
  std::vector<std::uint8_t> inside;
  // The window position snapped (snap()), where `inside` is 1; elsewhere x is kNotSnapped.
  std::vector<SnappedVertex> snapped;
  // The varyings are the lit colours of the front and back faces, not normal and position
  // (vertex_lighting.h): set-up lights the vertices it transforms again for clipping too.
  bool lit = false;
  // Where lit with material inputs: each vertex's back-face light sums, L_d xyz then L_s xyz
  // (light_vertices), which its triangles' inputs take (vertex_inputs) rather than light it again
  // for each (2 to 4 lightings a corner: a tenth of gouraud's frame on Suzanne, perf).
  std::vector<float> back_sums;
};

// Prepares `out` for the instance (sizes, matrices); then transform_vertices fills any range of it
// (the renderer's threads each fill all of it, for themselves: cpu_renderer.cpp).
template <class T>
void prepare_instance(const DrawList& list, int instance_index, InstanceVertices<T>& out);
template <class T>
void transform_vertices(const DrawList& list, std::size_t begin, std::size_t end, InstanceVertices<T>& v);

// Clips and sets up the instance's triangles [begin, end) (stages 2 and 3) that touch `share`'s
// rows, appending the survivors in the order llvmpipe draws them, each with the plane equations
// `varyings` asks for.
// A draw with material inputs (DrawItem::inputs) appends each record's TriangleInputsT to
// `inputs`, its index in the record.
template <class T>
void setup_triangles(const DrawList& list, const InstanceVertices<T>& v, std::size_t begin, std::size_t end,
                     ClipAttributes clip_mode, VaryingPlanes varyings, const RowShare& share,
                     std::vector<SetupTriangleT<T>>& out, std::vector<TriangleInputsT<T>>* inputs = nullptr);

// Vertex i of the instance as the clipper receives it: the vertex shader's outputs, with its
// material inputs, and lit where the varyings are lit colours (InstanceVertices::lit).
template <class T>
ClipVertexT<T> clip_vertex(const DrawList& list, const InstanceVertices<T>& v, std::uint32_t i, bool with_inputs);

// The same for a draw of lines or points (DrawItem's mesh topology), [begin, end) its primitives:
// each becomes the one or two records of the quad llvmpipe rasterizes for it, with its planes
// (setup_lines.cpp, docs/points-and-lines.md).
template <class T>
void setup_lines_and_points(const DrawList& list, const InstanceVertices<T>& v, std::size_t begin, std::size_t end,
                            ClipAttributes clip_mode, VaryingPlanes varyings, const RowShare& share,
                            std::vector<SetupTriangleT<T>>& out, std::vector<TriangleInputsT<T>>* inputs);

// The rectangle of pixels a frame's draws may touch: the viewport within the frame.
struct PixelBox {
  int x_lo, x_hi, y_lo, y_hi;
};

// Rows are drawn in bands of kBandRows, and each band by one thread, its owner (RowShare, setup.h)
// or whichever claims it first (RasterJob::band_queue): a thread sets up the scene's triangles
// that touch its bands (with a queue, all of them), in scene order, lists each in the bands of its
// own that its rows touch (bin_triangles), and draws each band's list in order. A pixel lies in
// one band and sees the scene's triangles in scene order: the output is the same whatever the
// thread count. 32 rows: fewer triangles straddle two bands than with 16 (drawn in
// each, with their edge walk set up twice; 'spheres' 1 % fewer raster instructions, 'tiny' 1-3 %
// faster), 1080p still gives 34 bands to share out, and a band of 1920 pixels (0.49 MB of colour
// and depth) stays in a 1 MB L2 cache while it is drawn.
constexpr int kBandShift = 5;
constexpr int kBandRows = 1 << kBandShift;

template <class T>
struct BandBins {
  std::vector<std::vector<const SetupTriangleT<T>*>> bands;
};

// Lists each of `triangles`, in order, in every band of `share` that its rows within `box` touch.
template <class T>
void bin_triangles(std::span<const SetupTriangleT<T>> triangles, PixelBox box, const RowShare& share, BandBins<T>& bins);

template <class T>
struct RasterJob {
  const BandBins<T>& bins;
  const std::vector<DrawItem>& items;  // per instance: its material (DrawList::items)
  const std::vector<EyeLight>& lights;
  bool ortho;
  const TwModel& model;  // float only; the double path is the exact formula
  EdgeMode edges;
  VaryingPlanes varyings;  // None: varyings from t_w along the span; else from the triangle's planes
  // The model's t_w computed by the shade stage itself (TwModel::inline_tw), chosen once per draw:
  // None with bounds or span statistics (they read the model's fill()) and for the double path.
  InlineTw inline_tw;
  SpanStats* stats;  // per thread, may be null
  PixelBox box;
  ShadeStaging* staging;  // per thread (shade_wide.h); null for the double path
  bool clear_bands;       // clear the bands' rows (all columns) as they are drawn: the thread's first draw
  // Shared by the frame's threads, when each has every band binned: the next band not yet claimed.
  // Null: the thread draws the bands `share` owns.
  std::atomic<int>* band_queue = nullptr;
  bool lit_vertices = false;  // gouraud: the varyings are lit colours (ShadeContext::lit_vertices)
  int rate = 1;               // rate:N (ShadeContext::rate)
  float chord_tolerance = 0;  // adaptive:TOL (ShadeContext::chord_tolerance)
  // The records' material inputs (SetupTriangleT::inputs), for the draws that have them.
  const TriangleInputsT<T>* inputs = nullptr;
};

// Draws the bands `share` owns, or, with a band queue, those it claims from it one after another,
// each band's listed triangles in order. With clear_bands, every band drawn is cleared too,
// whether or not a triangle touches it, just before it is drawn.
template <class T>
void raster_bands(const RasterJob<T>& job, const RowShare& share, Image& frame);

}  // namespace pcphong
