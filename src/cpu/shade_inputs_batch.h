// Stage 6, shade, for a textured triangle drawn without bounds on a wide target (shade_inputs.h):
// its spans' pixels staged as the spans come (stage_deferred: the depth test, the varyings, each
// texture's LODs and plans), then read, alpha-tested, given their coefficients, lit and written
// together (shade_inputs_end_triangle or flush_pending, or when MaterialReads is full), each stage a
// vector of pixels at a time (shade_wide.h's kernels), the per-pixel code's values bit for bit.
// Internal to shade_inputs.cpp and shade_inputs_batch.cpp.
#pragma once
#include "cpu/shade_inputs.h"

namespace pcphong {

struct ShadeStaging;
struct MaterialReads;
struct CoarseSums;
struct MaterialRows;

// Whether a draw's spans take this path: the float renderer on a wide target, without bounds, not
// unlit; rate:N's long spans too, whose pixels take their points' light sums (CoarseSums), and
// gouraud's, which take the vertices' (MaterialReads::light_sums).
bool draws_deferred(const InputSpan<float>& in, const Image& frame);

// Lights the staged pixels (ShadeStaging::material_pixels, their indices frame indices, -1
// skipped) with the wide target and writes them: a NaN channel as 0, alpha 1; with `alpha`,
// each blended over the frame by its own (alphaMode BLEND).
// With `sums`, rate:N's or gouraud's pixels: their colours from the light sums staged with them
// (WideCoarseColours), not a lighting.
void write_staged(const ShadeContext& ctx, ShadeStaging& wide, Image& frame, const float* alpha = nullptr,
                  const MaterialReads* sums = nullptr);

// Stages span [x0, x0 + count) of row y (t_w tw, its input ends in `in`), `read` the slots read and
// `used` the input varyings its pixels read; with `coarse`, rate:N's points, whose sums its pixels
// take. May shade the triangle's staged pixels first, when the batch is full or holds pixels lit
// the other way (a batch's pixels are all lit, or all take staged sums: rate:N's or gouraud's).
void stage_deferred(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                    const InputSpan<float>& in, const bool (&read)[kTextureSlots], const int* used, int used_count,
                    const float* tw, int x0, int count, int y, Image& frame, const CoarseSums* coarse = nullptr);

// A small triangle's spans staged together, where rows_together takes its rows and t_w is inline
// (in.inline_tw), pixels lit one by one: its rows' ends in the staging's MaterialRows
// (WideMaterialRowEnds, a lane a row), then all its pixels staged at once (the depth test and the
// varyings by WideMaterialRows, a full vector of the rows' pixels at a time, then each row's
// plans). The same pixels and values as stage_deferred row by row, where a span of three or four
// pixels filled a quarter of a vector and each of its steps paid a vector's fixed costs itself.
void stage_deferred_rows(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in,
                         const RowSpan<float>* spans, Image& frame);

}  // namespace pcphong
