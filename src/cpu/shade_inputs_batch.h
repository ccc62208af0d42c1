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

// Whether a draw's spans take this path, where they are not lit coarsely (rate:N's long spans): the
// float renderer on a wide target, without bounds, each pixel lit (not unlit, not gouraud).
bool draws_deferred(const ShadeContext& ctx, const InputSpan<float>& in, const Image& frame);

// Planes k of `planes` (k in `used`) at pixel (x, y) into out[k]: plane * w, or the plane itself
// without perspective (shade_inputs.cpp; built with FMA and without: PlaneT::at's std::fma is a
// libm call in the baseline build).
void float_planes_at(const PlaneT<float>* planes, const int* used, int count, int x, int y, float w, bool perspective,
                     float* out);

// Lights the staged pixels (ShadeStaging::material_pixels, their indices frame indices, -1
// skipped) with the wide target and writes them: a NaN channel as 0, alpha 1; with `alpha`,
// each blended over the frame by its own (alphaMode BLEND).
void write_staged(const ShadeContext& ctx, ShadeStaging& wide, Image& frame, const float* alpha = nullptr);

// Stages span [x0, x0 + count) of row y (t_w tw, its input ends in `in`), `read` the slots read and
// `used` the input varyings its pixels read; may shade the triangle's staged pixels first, when
// the batch is full.
void stage_deferred(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                    const InputSpan<float>& in, const bool (&read)[kTextureSlots], const int* used, int used_count,
                    const float* tw, int x0, int count, int y, Image& frame);

}  // namespace pcphong
