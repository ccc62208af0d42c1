// Stage 6, shade, across pixels: the same per-pixel computation as shade.cpp, a vector of pixels at
// a time (Google Highway, chosen when the program starts: AVX2 or AVX-512, both with fused
// multiply-adds). It must equal the scalar code bit for bit (tests/test_wide.cpp); shade.cpp is the
// specification. The only file that includes Highway is shade_wide.cpp.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "cpu/shade.h"
#include "cpu/shade_inputs.h"
#include "cpu/shading_plan.h"
#include "cpu/texture_sample.h"

namespace pcphong {

// Shades the span as shade_span<float> would. Depth, bounds and ids are written at once;
// a colour may wait in ctx.staging until a vector of pixels is full, at the latest until
// shade_flush_wide, which must follow the last span of a band of rows (before other code reads the
// frame or another thread draws those rows).
using WideShadeKernel = void (*)(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                                 const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb,
                                 Image& frame);

// A triangle's covered rows in a band (n of them, their span ends not yet found), shaded as
// span_ends and shade_span_float would shade each in turn with t_w inline (InlineTw::Exact or
// Linear, no records, edges exact or screen-linear; rate:N's and adaptive:TOL's with exact t_w,
// whose spans of fewer than kCoarseFrom pixels are lit at every pixel) or the planes' varyings: a
// vector of pixels at a time across its rows, each row's ends found a lane a row and looked up
// per pixel (shade_wide_rows-inl.h). For the triangles rows_together picks.
using WideRowsKernel = void (*)(const ShadeContext& ctx, const SetupTriangle& t, const EdgeWalk& walk, EdgeMode edges,
                                const RowSpan<float>* rows, int n, Image& frame);

// Whether a triangle's rows are shaded together (WideRowsKernel) on a target of `lanes` floats:
// rows of at most half a vector of pixels on average, where they hold half a vector or more.
// Longer rows fill most of a vector by themselves, and a triangle of a few pixels (most of
// MetalRoughSpheresNoTextures' and 'tiny''s) costs less staged pixel by pixel than looked up in
// tables. Inline, asked before the kernel is called: a call per triangle that returned at once was
// 8 % of those two scenes' frames (1 M and 100 k triangles).
// rate:N and adaptive:TOL light a span of kCoarseFrom pixels or more coarsely: their triangles
// are taken only where every row is shorter (`longest`).
inline bool rows_together(const RowSpan<float>* rows, int n, int lanes, int longest) {
  if (n < 2 || n > 2 * lanes) return false;
  int pixels = 0, widest = 0;
  for (int r = 0; r < n; ++r) {
    const int count = rows[r].px.x1 - rows[r].px.x0;
    pixels += count;
    widest = std::max(widest, count);
  }
  return 2 * pixels >= lanes && 2 * pixels <= n * lanes && widest <= longest;
}

// Image::clear(begin, end) with the chosen target's stores (the same values).
using WideClear = void (*)(Image& frame, std::size_t begin, std::size_t end);

// rate:N's shading points of a span (ShadeContext::rate), and adaptive:TOL's top, refined and
// extra points of a queue of spans: t_w, 1 / (the next point's t_w - t_w), the varyings (normal xyz, position xyz),
// the lit colour, and each light's N.L and max(R.V, 0) (for adaptive's plan), with room past the
// last point for a vector loaded from any point.
// For adaptive's bound also the lengths the lighting took: of the normal, of the position and of
// each point light's vector (chord_length's).
struct CoarsePoints {
  std::vector<float> tw, inv, varying[6], colour[3], ndl[kMaxLights], rdv[kMaxLights];
  std::vector<float> normal_length, position_length, light_distance[kMaxLights];
  std::vector<float> sums[6];  // a textured span's points' light sums, L_d xyz then L_s xyz (CoarseLightSums)
  void resize(std::size_t n) {
    if (tw.size() >= n) return;
    for (std::vector<float>* v : {&tw, &inv, &varying[0], &varying[1], &varying[2], &varying[3], &varying[4],
                                  &varying[5], &colour[0], &colour[1], &colour[2], &normal_length, &position_length})
      v->resize(n);
    for (std::vector<float>& v : sums) v.resize(n);
    for (int j = 0; j < kMaxLights; ++j) {
      ndl[j].resize(n);
      rdv[j].resize(n);
      light_distance[j].resize(n);
    }
  }
};

// The windows of a vector of WindowStrides (shade_wide.cpp), each lane's: its first and last pixel
// in the t_w array it reads, its span's last pixel there, and its span's |dN| and |dP|
// (ChordSpan::dn, dp).
struct WindowLanes {
  const std::int32_t *start, *stop, *last;
  const float *dn, *dp;
};

// A long span of adaptive:TOL waiting with others of its triangle to be shaded (ShadeSpanAdaptive):
// its ends, pixels and place, and where its t_w, top points and coverage are kept.
struct QueuedSpan {
  SpanEnd a, b;
  SpanPixels<float> span;
  int x0 = 0, y = 0;
  float bound_lsb = 0;
  // Offsets into AdaptivePoints::queued_tw, ShadeStaging::coarse (-1: the span shows no pixel),
  // AdaptivePoints::refined and AdaptivePoints::extra.
  int tw = 0, top = 0, refined = 0, extra = 0;
  SpanChanges changes{};   // its |dN| and |dP| (ChordSpan::dn, dp), in its windows' lanes
  bool whole = false;      // every top window interpolated whole
  float whole_bound = 0;   // then the largest of their bounds
};

// adaptive:TOL's queue (ShadeContext::chord_tolerance; shade_wide.cpp, ShadeQueue): one
// triangle's long spans, their t_w one after another, the triangle, its lighting and the kernel
// that shades them (null: nothing queued), and its chord span; and what the queue's rounds keep
// for all its spans at once: the pixels each shows, its top and refined windows' decisions, its
// refined points and its plan's other points (lit), and its plan. A span's pixels are then interpolated
// from all its points in order (`all`), with each pixel's segment (the point at or before it) and
// each point's pixel.
struct AdaptivePoints {
  std::vector<QueuedSpan> queue;
  std::vector<float> queued_tw;  // the first queued_tw_count hold the queue's
  int queued_tw_count = 0;
  const void* queued_triangle = nullptr;
  ShadeContext queued_ctx;
  void (*shade_queue)(ShadeStaging&, Image&) = nullptr;
  ChordSpan chord;  // the triangle's lighting as the chord bound takes it (its spans' dn, dp: QueuedSpan)
  // Per queued span.
  std::vector<SpanCoverage> coverage;
  std::vector<RefinedPoints> refined_at;
  std::vector<ShadingPlan> plans;
  // Per point or window of the queue, from QueuedSpan's offsets.
  CoarsePoints refined, extra;
  std::vector<WindowPlan> top_plans, sub_plans;
  std::vector<std::int32_t> strides;  // WindowStrides' decisions, a vector of windows at a time
  std::vector<float> bounds;
  std::vector<std::int32_t> lane_start, lane_stop, lane_last;  // WindowLanes' arrays
  std::vector<float> lane_dn, lane_dp;
  WindowLanes lanes(std::size_t n) {
    for (std::vector<std::int32_t>* v : {&lane_start, &lane_stop, &lane_last}) v->resize(n);
    lane_dn.resize(n);
    lane_dp.resize(n);
    return {lane_start.data(), lane_stop.data(), lane_last.data(), lane_dn.data(), lane_dp.data()};
  }
  // The span being written.
  CoarsePoints all;
  std::vector<std::int32_t> segment, pixel;
  std::vector<std::int32_t> lit_apart;  // per pixel: -1 in a window lit at every pixel, else 0
};

// A textured span's lit pixels (shade_inputs.cpp), staged for the wide lighting: each one's unit
// normal (mapped and faced), eye position and coefficients (phong_at), and the colour phong_as
// gives them, written back. Its arrays hold a vector's room past `count`, in which the kernel
// lights what they hold (zeros at first).
struct MaterialPixels {
  static constexpr std::size_t kRoom = 16;  // the widest target's lanes (AVX-512)
  std::vector<float> normal[3], position[3], ambient[3], diffuse[3], specular[3], shininess, colour[3];
  std::vector<std::int32_t> pixel;  // the pixel's index in its span
  // With pack8 the kernel also writes each colour as the 8-bit frame takes it (to_rgba8, alpha 1);
  // with blend_alpha as well (alphaMode BLEND), blended over `under`, the frame's value beneath each
  // (blend_over of from_rgba8, then to_rgba8), by each one's alpha (a vector's room past count).
  bool pack8 = false;
  const float* blend_alpha = nullptr;
  std::vector<std::int32_t> packed, under;
  int count = 0;
  void reserve(std::size_t n) {
    if (shininess.size() >= n + kRoom) return;
    packed.resize(n + kRoom);
    under.resize(n + kRoom);
    for (int c = 0; c < 3; ++c)
      for (std::vector<float>* v : {&normal[c], &position[c], &ambient[c], &diffuse[c], &specular[c], &colour[c]}) v->resize(n + kRoom);
    shininess.resize(n + kRoom);
    pixel.resize(n + kRoom);
  }
};

// A textured triangle's pixels waiting for their texture reads and lighting (shade_inputs.cpp, the
// float renderer without bounds, every pixel lit one by one), its spans' one after another: each
// one's frame index (-1 once discarded), its index in its span and depth, its varyings (normal and
// position as interpolated, then the inputs: transform.h's kInputVaryings), and per texture slot
// its read's fraction (the runs of alike plans beside) and the texel read. Its arrays hold a vector's room past `count` (the wide
// kernels' tails read and write there). At most kBatch pixels wait (their arrays stay in cache).
struct MaterialReads {
  static constexpr std::size_t kRoom = 16;
  static constexpr int kBatch = 2048;
  static constexpr int kNormal = 0, kPosition = 3, kInputs = 6, kVaryings = kInputs + kInputVaryings;
  std::vector<float> varying[kVaryings], fraction[kTextureSlots], texel[kTextureSlots][4];
  // Per slot, its runs of pixels of alike plans: each run's first pixel and plan.
  struct Run {
    int from;
    ReadPlan plan;
  };
  std::vector<Run> runs[kTextureSlots];
  // The quads of one quad row of the triangle being staged, from x = qx0 on, two pixels apart, and
  // per slot their plans: a quad's LOD is the same for the spans of both its pixel rows
  // (MESA-TEXTURES.md: one LOD per 2x2 quad), so the second span finds its plans here. qy = -1:
  // none (forget_quad_row, at each triangle's end).
  struct QuadRow {
    int qy = -1, qx0 = 0, quads = 0;
    bool holds(int y, int x0, int n) const { return qy == y && x0 >= qx0 && x0 + 2 * n <= qx0 + 2 * quads; }
  };
  QuadRow quad_row;
  // Per slot, each quad's plan and the quad after the last of those alike from it on (alike_until:
  // a span's quads are all alike when its first quad's reaches past its last), and each pixel's
  // fraction from x = qx0 on (its quad's, copied to both its columns: a span's are then copied).
  std::vector<ReadPlan> quad_plans[kTextureSlots];
  std::vector<std::int32_t> alike_until[kTextureSlots];
  std::vector<float> column_fraction[kTextureSlots];
  std::vector<std::int32_t> pixel, in_span;
  std::vector<std::int32_t> row;  // a small triangle's pixel's row (MaterialRows), staged together
  std::vector<QuadLod> lods[kTextureSlots];  // each slot's, of a quad row's quads (and their 4x2 blocks' partners)
  // The slot whose LODs, and whose plans, runs and fractions, slot k takes (itself, or an earlier
  // slot's alike: shade_inputs_batch.cpp, find_twins), for the triangle being staged.
  int lod_source[kTextureSlots] = {}, plan_source[kTextureSlots] = {};
  std::vector<float> depth;    // the depths of the pixels that pass the depth test
  std::vector<float> alpha;    // their base colours' alphas
  // Where the batch's pixels take staged light sums, not a lighting (staged_sums: rate:N's long
  // spans, gouraud's): each pixel's L_d xyz, L_s xyz, from its span's points or from the vertices'
  // (the face's, of its varyings).
  std::vector<float> light_sums[6];
  std::vector<float> span_sums[6];  // the wide kernel's: a span's pixels' (WideCoarseSpanSums)
  bool staged_sums = false;
  bool colour = true;  // the pixels' colour varyings are staged (UsedVaryings::colour), else 1
  int count = 0;
  // Where a draw lets its triangles' pixels wait together (shade_inputs_batch.cpp, waits_across:
  // opaque, nothing discarded, lit at every pixel, no ids), their depths are written as they pass
  // (depth_at_staging) and they wait for the draw's next triangles of the same facing: the lighting
  // (with the facing) and the draw's inputs their flush takes.
  bool depth_at_staging = false;
  ShadeContext pending_ctx{};
  InputSpan<float> pending_in{};
  void forget_quad_row() { quad_row.qy = -1; }
  void reserve(std::size_t n) {
    if (pixel.size() >= n + kRoom) return;
    n = std::max(n, std::size_t(kBatch));
    for (std::vector<float>& k : varying) k.resize(n + kRoom);
    for (auto& slot : texel)
      for (std::vector<float>& c : slot) c.resize(n + kRoom);
    for (std::vector<float>& f : fraction) f.resize(n + kRoom);
    for (std::vector<float>* v : {&depth, &alpha}) v->resize(n + kRoom);
    for (std::vector<float>& k : light_sums) k.resize(n + kRoom);
    pixel.resize(n + kRoom);
    in_span.resize(n + kRoom);
    row.resize(n + kRoom);
  }
};

// rate:N's shading points of a long span (shade_inputs.cpp, light_points), as the wide kernel
// leaves them (CoarsePoints, a vector's room past them): their t_w, each segment's
// 1 / (t_w,k1 - t_w,k0) (0 where the two are equal, and at the last point), and the light sums
// L_d xyz, L_s xyz at each, a channel an array. A pixel staged with them takes its sums
// interpolated between its segment's points (coarse_colour), not a lighting.
struct CoarseSums {
  const float* tw = nullptr;
  const float* inv = nullptr;
  const float* sums[6] = {};
  int points = 0, rate = 1;
};
inline CoarseSums coarse_sums(const CoarsePoints& c, int points, int rate) {
  return {c.tw.data(), c.inv.data(), {c.sums[0].data(), c.sums[1].data(), c.sums[2].data(), c.sums[3].data(),
                                      c.sums[4].data(), c.sums[5].data()}, points, rate};
}

// A span's ends as the deferred reads' varyings are interpolated from them (MaterialReads' order):
// varying k of a pixel of t_w w is start[k] + w * change[k], change[k] = its end's - its start's,
// as shade_inputs_span interpolates it; only the `used` ones.
// With tw_inline (Exact or Linear) the pixels' t_w are not read from an array but computed from the
// span's t_v, (offset0 + i) * inv_length, as the untextured kernel computes them: eq. 4 from oow_a
// and oow_b (exact_tw), or t_v itself.
struct MaterialSpanEnds {
  float start[MaterialReads::kVaryings], change[MaterialReads::kVaryings];
  int used[MaterialReads::kVaryings];
  int used_count = 0;
  InlineTw tw_inline = InlineTw::None;
  float offset0 = 0, inv_length = 0, oow_a = 0, oow_b = 0;
};

// A small textured triangle's rows, staged together where rows_together takes them and t_w is
// inline (WideMaterialRows): each row's place, its t_w's parameters (SpanParams' offset0 and
// inv_length, its ends' 1/w) and its varyings' ends (MaterialSpanEnds' start and change, a row
// each), and the rows' pixels in turn (row_of, in_row: each one's row and its index in the row's
// span; past the last, a vector's room of the last one again). Filled by WideMaterialRowEnds.
struct MaterialRows {
  static constexpr int kLanes = 16;         // the widest target's floats a vector
  static constexpr int kRows = 2 * kLanes;  // rows_together's most
  static constexpr int kPixels = kLanes * kLanes + 2 * kLanes;  // its most (kRows rows of kLanes / 2 on average), and room
  alignas(64) float offset0[kRows], inv_length[kRows], oow_a[kRows], oow_b[kRows], y[kRows];
  alignas(64) std::int32_t x0[kRows], index[kRows];
  alignas(64) float start[MaterialReads::kVaryings][kRows], change[MaterialReads::kVaryings][kRows];
  alignas(64) std::int32_t row_of[kPixels], in_row[kPixels];
  int used[MaterialReads::kVaryings];
  int used_count = 0;
  InlineTw tw = InlineTw::Exact;
  int rows = 0, pixels = 0;
};

// A triangle's planes as the deferred reads' varyings are evaluated from them (plane and gouraud,
// VaryingPlanes): plane[k] at a pixel, divided by the 1/w plane's value there with perspective,
// goes to out[k] at the pixel's index in MaterialReads (a varying's array, or for gouraud a light
// sum's), for k < count.
struct MaterialPlanes {
  PlaneT<float> oow;
  PlaneT<float> plane[MaterialReads::kVaryings];
  float* out[MaterialReads::kVaryings];
  int count = 0;
  bool perspective = false;
};

// The wide kernels of a textured span's deferred pixels (the chosen target's; shade_inputs_wide-inl.h):
// the varyings of pixels [from, count) at t_w tw[in_span] (span_count: tw's length), and all their
// coefficients and faced unit
// normals from their texels as phong_at, shader_normalize, normal_mapped and the facing give them,
// into `px`.
using WideMaterialVaryings = void (*)(const MaterialSpanEnds& ends, const float* tw, int span_count, int from, MaterialReads& reads);
// The varyings of pixels [from, count) of row y of a span from x0 on, from the planes
// (shade_inputs_batch.cpp, plane_varyings).
using WideMaterialPlaneVaryings = void (*)(const MaterialPlanes& planes, int x0, int y, int from, MaterialReads& reads);
// The depth test of a textured span's pixels [x0, x0 + count) of row y (shade_pixels' test), those
// that pass appended to `reads` with their depths, frame indices and indices in the span.
// With write_depth, the passing pixels' depths are written to the frame too.
using WideMaterialDepthTest = void (*)(const SetupTriangle& t, Image& frame, int x0, int count, int y, bool write_depth,
                                       MaterialReads& reads);
// The depth test of a small triangle's rows' pixels (TestDepth's, each lane at its own row), those
// that pass appended to `reads` with their depths, frame indices, indices in their spans and rows
// (with write_depth their depths written to the frame too), then their varyings from t_w along
// their rows (MaterialVaryings' with t_w inline, each lane its row's values).
using WideMaterialRows = void (*)(const SetupTriangle& t, const MaterialRows& rows, Image& frame, bool write_depth,
                                  MaterialReads& reads);
// The rows' ends (span_ends_with_inputs' of rows [0, n), with the inputs `used`), places, t_w's
// parameters and pixels into `rows`, a lane a row (shade_wide_rows-inl.h).
using WideMaterialRowEnds = void (*)(const EdgeWalk& w, EdgeMode mode, const SetupTriangle& t,
                                     const TriangleInputsT<float>& in, const int* used, int used_count,
                                     const RowSpan<float>* spans, int n, const Image& frame, MaterialRows& rows);
using WideMaterialCoefficients = void (*)(const MaterialInputs& m, const bool (&read)[kTextureSlots], bool flip,
                                          const MaterialReads& reads, MaterialPixels& px);
// The light sums of a coarse span's staged pixels, from `from` on, as shade_inputs.cpp's
// coarse_colour takes each pixel's, into reads.light_sums; tw the span's t_w.
using WideCoarseSpanSums = void (*)(const CoarseSums& sums, const float* tw, int count, int from, MaterialReads& reads);
// The colours of pixels that take staged light sums (shade_inputs.cpp: rate:N's coarse_colour,
// gouraud_colour) into px.colour, and with px.pack8 packed as PackRgba8 packs them, or blended
// as BlendPackRgba8 blends them where px.blend_alpha is given.
using WideCoarseColours = void (*)(const MaterialReads& reads, MaterialPixels& px);

// light_points (shade_inputs.cpp) of a textured span for rate:N, float: its shading points (every
// ctx.rate-th pixel of the span's t_w `tw` and its last), their normals and positions from t_w,
// and light_sums_as at each, into `scratch` a channel an array (CoarseSums' layout: tw, inv, sums);
// where point_tw is given, also `points` of each array for the scalar code: the points' t_w, each
// segment's 1 / (t_w,k1 - t_w,k0) (0 where the two are equal), L_d and L_s.
struct CoarsePoints;
using WideCoarseLightSums = void (*)(const ShadeContext& ctx, const SpanEnd& a, const SpanEnd& b, float shininess,
                                     const float* tw, int count, CoarsePoints& scratch, float* point_tw, float* inv,
                                     glm::vec3* diffuse, glm::vec3* specular);

// Pixels that passed the depth test, with their varyings, waiting to fill a vector: a short span
// fills few lanes of a vector of 8 or 16, so the spans of one triangle, and of the triangles after
// it that are lit alike (same material, lights and facing), are packed together before lighting
// (a triangle of a pixel or two no longer lights a whole vector). One per drawing thread, owned by
// its caller and reached through ShadeContext::staging: a thread_local here cost a call to
// __tls_get_addr per span once the renderer is position-independent code (2.5 % of the shade
// stage's instructions on 'tiny', callgrind). Colours are the only writes that wait, and they are
// written in the order the pixels were staged, so a later triangle's colour still lands last:
// staged pixels are lit before any pixel of a later triangle is lit where it stands, and before
// the lighting changes, and at the end of a band of rows (shade_flush_wide).
// Vectors more than three quarters full are lit where they stand, but they too wait, across spans
// and triangles lit alike, until kLitTogether of them are at hand (held): they are lit in the
// order they came, before any staged pixel, and staged pixels of an earlier triangle are lit
// before a vector is held, so colours still land in scene order.
struct alignas(64) ShadeStaging {
  // The vectors lit together (kLitTogether, shade_wide.cpp) and a vector past them, of the widest
  // target (AVX-512: 16 floats).
  static constexpr int kCapacity = 80;
  float v[6][kCapacity];                // normal xyz, position xyz
  std::int32_t pixel[kCapacity];        // index into the frame
  int count = 0;
  // The held vectors: kLitTogether of the widest target's, slot k's lanes from k * lanes.
  static constexpr int kHeldLanes = 64;
  alignas(64) float held[6][kHeldLanes];           // normal xyz, position xyz
  alignas(64) std::int32_t held_pass[kHeldLanes];  // the lanes to write: all bits set, or none
  std::size_t held_at[kHeldLanes / 16];  // the frame index of each vector's first lane
  int holding = 0;
  ShadeContext ctx;                // how the staged pixels are lit
  const void* triangle = nullptr;  // the triangle that staged last
  int from_triangle = 0;           // how many of the staged pixels (the last ones) are that triangle's
  // The chosen target's kernel for the draw and its flush (set_wide_kernels, once per draw); null
  // where the scalar code runs.
  WideShadeKernel kernel = nullptr;
  WideRowsKernel rows_kernel = nullptr;  // where the draw's kind has one (WideRowsKernel), else null
  int rows_lanes = 0;                    // the rows kernel's target's lanes (rows_together)
  int rows_longest = 0;                  // and the longest row it takes
  void (*flush)(ShadeStaging&, Image&) = nullptr;
  WideClear clear = nullptr;  // the bands' clear as they are drawn (raster_bands)
  WideClear clear_stream = nullptr;  // the same with non-temporal stores, for pixels nothing draws
  // phong_as of a textured span's staged pixels (MaterialPixels), for shade_inputs.cpp.
  void (*light_material)(const ShadeContext&, MaterialPixels&) = nullptr;
  MaterialPixels material_pixels;
  // The float path of a textured span's reads, a run of pixels at a time (texture_sample.h), and
  // the pixels waiting for them (shade_inputs.cpp).
  WideTextureReads sample_run = nullptr;
  WideQuadLods quad_lods = nullptr;
  WideMaterialDepthTest material_depth_test = nullptr;
  WideMaterialRows material_rows = nullptr;
  WideMaterialRowEnds material_row_ends = nullptr;
  MaterialRows material_row_table;  // its rows, filled by the triangle being staged
  WideMaterialVaryings material_varyings = nullptr;
  WideMaterialPlaneVaryings material_plane_varyings = nullptr;
  WideMaterialCoefficients material_coefficients = nullptr;
  WideCoarseLightSums coarse_light_sums = nullptr;
  WideCoarseSpanSums coarse_span_sums = nullptr;
  WideCoarseColours coarse_colours = nullptr;
  MaterialReads material_reads;
  CoarsePoints coarse;  // rate:N's points for the span being shaded; adaptive:TOL's top points for its queue
  AdaptivePoints adaptive;
};

// The float renderer's call for a span: the draw's wide kernel where set_wide_kernels gave it one,
// called directly (a call fewer per span than through shade_span<float>: 1.5 % of the frame's
// instructions on 'tiny', Duck and Suzanne at 1080p, callgrind), else the scalar code.
inline void shade_span_float(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                             const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb,
                             Image& frame) {
  if (ctx.staging && ctx.staging->kernel) return ctx.staging->kernel(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
  shade_span<float>(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
}

// What a draw asks of the shade stage, the same for all its spans: the kernel is compiled for each
// kind (templates), so that none of these is tested per vector of pixels. (Specialising the
// lighting on each light's kind as well was measured and left out: a kernel with corridor's three
// lights fixed at compile time ran 31.3 M instructions against the generic loop's 31.4 M,
// callgrind, 640x480, and no faster.)
struct WideDraw {
  VaryingPlanes varyings = VaryingPlanes::None;
  InlineTw inline_tw = InlineTw::None;  // with VaryingPlanes::None
  bool records = false;                 // error bounds or triangle ids are written
  bool orthographic = false;            // the view vector is (0, 0, 1), not normalize(-position)
  bool lit_vertices = false;            // gouraud: the planes' varyings are colours, written unlit
  int rate = 1;                         // rate:N: coarse shading along spans (ShadeContext::rate)
  bool adaptive_shading = false;        // adaptive:TOL's (ShadeContext::chord_tolerance)
};

// Sets staging's kernel and flush for a draw of this kind on the chosen target, or null where
// the scalar code runs (no suitable target on this CPU, or the scalar code was asked for). Looked
// up once per draw, not per span.
void set_wide_kernels(ShadeStaging& staging, const WideDraw& draw);

// The lighting of a block of vertices (vertex_lighting.h, VertexLightBlock): each face's (the back
// only where double_sided) for each of `materials`, light_vertex's phong of the normalized normal,
// negated for the back face. The chosen target's, or null where the scalar code runs.
struct VertexLightBlock;
using WideVertexLighting = void (*)(const std::vector<EyeLight>& lights, bool orthographic, const PhongMaterial* const* materials,
                                    int material_count, bool double_sided, VertexLightBlock& block);
WideVertexLighting wide_vertex_lighting();

// Lights and writes the pixels `staging` still holds.
void shade_flush_wide(ShadeStaging& staging, Image& frame);

// The wide targets this build has and this CPU runs, best first ("avx3", "avx2"); "scalar" is
// always possible.
std::vector<std::string> available_simd_targets();
// Chooses the target: "auto" (the best available, the default), "scalar", or one of
// available_simd_targets(). Throws std::invalid_argument for another name. The environment
// variable PCPHONG_SIMD sets the default.
void set_simd_target(const std::string& name);
// The target in use: "avx3", "avx2" or "scalar".
std::string simd_target();

}  // namespace pcphong
