// Stage 6, shade, for a draw with material inputs (core/lighting.h, MaterialInputs): per pixel
// the texture coordinates and colour, by the model's t_w along the span as the normal is (or from
// the triangle's planes for plane and plane-noperspective), the base colour factor * texel *
// colour, the Phong coefficients from it (phong_at), then lit as shade.cpp lights. The texture's
// LOD comes from the triangle's planes whatever the model (docs/textures.md). Without bounds, on a
// wide target, a span is shaded a stage at a time with the rest of its triangle, or of its draw's
// triangles (stage_deferred, shade_inputs_end_triangle): depth test, varyings, each texture's LODs and plans, then the reads in runs
// of alike plans, the alpha test, coefficients, lighting and writes, each stage's wide kernel
// (texture_sample_wide-inl.h, shade_inputs_wide-inl.h, shade_wide.cpp) held to the per-pixel
// code bit for bit. With bounds, or coarse (rate:N), unlit or gouraud pixels, the per-pixel code
// runs, its lit pixels' lighting still a vector at a time (MaterialPixels). An untextured draw keeps
// the span kernel and pays nothing for this path.
#pragma once
#include "cpu/shade.h"

namespace pcphong {

struct TextureView;
struct ShadeStaging;  // shade_wide.h

// The input varyings a draw's pixels read, the only ones interpolated (used_varyings): the
// coordinates of the textures read, the colour, the tangent under a normal texture, gouraud's
// back-face sums; in order.
struct UsedVaryings {
  int k[kInputVaryings];
  int count = 0;
  // Whether the colour is among them: not where it is 1 at every pixel (colour_is_one,
  // raster_inputs_triangle: a span model's, every vertex's colour (1, 1, 1, 1), as without
  // COLOR_0, the clipper's too). a + t_w (b - a) is then 1 exactly (t_w finite: eq. 4 of positive
  // 1/w), and (factor * texel) * 1 is factor * texel, so the pixels keep their bits.
  bool colour = true;
};
UsedVaryings used_varyings(const ShadeContext& ctx, const MaterialInputs& m, const TextureView* textures,
                           bool colour_is_one);
// Every input varying (a bound's colour term takes the change of all of them, shade_inputs_span).
const UsedVaryings& every_varying();

template <class T>
struct InputSpan {
  const MaterialInputs* inputs;
  const TextureView* textures;  // kTextureSlots of them; one without levels is not read
  const TriangleInputsT<T>* triangle;
  InputVaryingsT<T> a, b;  // at the span's ends (input_span_ends)
  bool perspective;        // the planes are over w (TriangleInputsT), not screen-linear
  float tw_error = 0;      // the model's bound on |t_w - exact t_w| on this span (with bounds)
  const PhongMaterial* largest = nullptr;  // the largest coefficients (largest_coefficients), for bounds
  // The drawing thread's staging, whose light_material (the chosen wide target's) lights the span's
  // pixels after their inputs are read, a vector at a time; null, or without one: phong_as per pixel.
  ShadeStaging* wide = nullptr;
  const UsedVaryings* used = nullptr;  // what its pixels read (used_varyings)
  // The model's t_w computed by the deferred reads per pixel, from the span's t_v (offset0 and
  // inv_length, span_params'), not read from tw (TwModel::inline_tw: Exact or Linear), where every
  // span of the triangle is deferred and none is coarse (raster_inputs_triangle).
  InlineTw inline_tw = InlineTw::None;
  float offset0 = 0, inv_length = 0;
};

// Shades pixels [x0, x0 + count) of row y, pixel i's t_w tw[i] (unread with planes). Under
// rate:N (ctx.rate > 1) a span of at least kCoarseFrom pixels is lit coarsely, the texture read at
// every pixel: the diffuse and specular light sums at its shading points, interpolated in t_w
// between them, and each pixel's colour k_a + k_d L_d + k_s L_s from its own coefficients
// (docs/textures.md, "Coarse lighting"); with a metallic-roughness texture, whose exponent varies
// per pixel, every pixel is lit. Where the
// frame records bounds, a pixel's is `bound_lsb` (the lighting's, from t_w) plus its material
// inputs' terms: each texture's (texel_spread: the read may land on a neighbouring texel or weight)
// and the colour's (tw_error times its change along the span), carried through the coefficients
// to the lit colour (docs/textures.md, "The bound").
template <class T>
void shade_inputs_span(const ShadeContext& ctx, const SetupTriangleT<T>& t, const SpanEndT<T>& a, const SpanEndT<T>& b,
                       const InputSpan<T>& in, const T* tw, int x0, int count, int y, float bound_lsb, Image& frame);

// The float renderer's textured spans without bounds wait, with the rest of their triangle's, to be
// read and lit together (shade_inputs_batch.cpp, stage_deferred). An opaque draw's triangles of one
// facing wait together, their depths written as they pass (nothing is discarded and each colour
// still lands in order); others' are shaded at each triangle's end. begin_triangle precedes a
// triangle's first span (it shades what waits, if it is of another draw or facing, or may not wait
// with this triangle), end_triangle follows its last, and flush_pending shades what waits before a
// triangle without material inputs is drawn and at a band's end.
void shade_inputs_begin_triangle(const ShadeContext& ctx, const InputSpan<float>& in, Image& frame);
void shade_inputs_end_triangle(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in, Image& frame);
void shade_inputs_flush_pending(ShadeStaging& staging, Image& frame);

}  // namespace pcphong
