// A textured triangle's spans shaded a stage at a time, together (shade_inputs_batch.h).
#include "cpu/shade_inputs_batch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <vector>

#include "cpu/shade_wide.h"
#include "cpu/texture_sample.h"

namespace pcphong {

// The staged pixels, lit by the wide target (phong_as, bit for bit), their colours written at their
// frame indices as shade_inputs_span writes a lit pixel's: a NaN as 0, alpha 1; with `alpha` (a
// deferred batch's base alphas, blended), blended over the frame as shade_pixels blends. A pixel of
// index -1 (discarded) is skipped.
void write_staged(const ShadeContext& ctx, ShadeStaging& wide, Image& frame, const float* alpha, const MaterialReads* sums) {
  MaterialPixels& px = wide.material_pixels;
  // An 8-bit frame's pixels are packed by the kernel, blended there too (what is under a blended
  // pixel read first: a batch's pixels are of one triangle, each its own).
  px.pack8 = frame.format == ColourFormat::Unorm8;
  px.blend_alpha = px.pack8 ? alpha : nullptr;
  // Locals, as in alpha_test_and_write: the compiler would reload the members after each store.
  const std::int32_t* pixel = px.pixel.data();
  Rgba8* rgba8 = frame.rgba8.data();
  const std::size_t count = std::size_t(px.count);
  if (px.blend_alpha) {
    std::int32_t* under = px.under.data();
    for (std::size_t j = 0; j < count; ++j)
      if (pixel[j] >= 0) std::memcpy(&under[j], &rgba8[std::size_t(pixel[j])], sizeof(Rgba8));
  }
  if (sums) wide.coarse_colours(*sums, px);
  else wide.light_material(ctx, px);
  if (px.pack8) {  // PackRgba8 or BlendPackRgba8: to_rgba8 of the colour below, a NaN channel 0
    const std::int32_t* packed = px.packed.data();
    for (std::size_t j = 0; j < count; ++j)
      if (pixel[j] >= 0) std::memcpy(static_cast<void*>(&rgba8[std::size_t(pixel[j])]), &packed[j], sizeof(Rgba8));
    px.count = 0;
    return;
  }
  for (std::size_t j = 0; j < std::size_t(px.count); ++j) {
    if (px.pixel[j] < 0) continue;
    glm::vec4 c(px.colour[0][j], px.colour[1][j], px.colour[2][j], 1.0f);
    for (int k = 0; k < 3; ++k)
      if (std::isnan(c[k])) c[k] = 0.0f;
    const std::size_t at = std::size_t(px.pixel[j]);
    if (alpha) {
      const glm::vec4 dst = frame.format == ColourFormat::Float ? frame.rgba[at] : from_rgba8(frame.rgba8[at]);
      c = blend_over(dst, glm::vec3(c), alpha[j]);
    }
    if (frame.format == ColourFormat::Float) frame.rgba[at] = c;
    else frame.rgba8[at] = to_rgba8(c);
  }
  px.count = 0;
}

namespace {

// One slot's LODs for the quads of row y from x = qx0 on, two pixels apart (MaterialReads::lods).
void quad_lods(const SetupTriangle& t, const InputSpan<float>& in, int slot, const ShadeStaging& wide, int qx0, int y,
               int quads, QuadLod* out) {
  const InputTexture& tex = in.inputs->textures[slot];
  const TextureView& view = in.textures[slot];
  const int k = kTexcoordVarying[tex.texcoord];
  const PlaneT<float>&s = in.triangle->plane[k], &tt = in.triangle->plane[k + 1];
  const CoordPlanes planes{{t.oow.a0, t.oow.dadx, t.oow.dady}, {s.a0, s.dadx, s.dady}, {tt.a0, tt.dadx, tt.dady}, in.perspective};
  wide.quad_lods(planes, view, tex.sampler, qx0, y & ~1, quads, out);
}

// For each slot read, the earlier slot whose LODs it shares: read through the same texture
// coordinates, an image of the same size and level count, the same filters (all quad_lod reads of
// an image and sampler); and whose plans it shares too: read on the same path (read_plan: the path
// and the level count). Real scenes' maps are mostly alike (Suzanne's, VC's: base colour and one
// linear map; LightsPunctualLamp's four): one LOD for them all, one plan per path. Else itself.
void find_twins(const InputSpan<float>& in, const bool (&read)[kTextureSlots], MaterialReads& reads) {
  for (int slot = 0; slot < kTextureSlots; ++slot) {
    reads.lod_source[slot] = reads.plan_source[slot] = slot;
    if (!read[slot]) continue;
    const InputTexture& tex = in.inputs->textures[slot];
    const TextureView& view = in.textures[slot];
    for (int r = 0; r < slot; ++r) {
      const InputTexture& other = in.inputs->textures[r];
      const TextureView& other_view = in.textures[r];
      const bool lods_alike = read[r] && other.texcoord == tex.texcoord && other_view.levels.size() == view.levels.size() &&
                              other_view.levels[0].width == view.levels[0].width &&
                              other_view.levels[0].height == view.levels[0].height && other.sampler.min == tex.sampler.min &&
                              other.sampler.mag == tex.sampler.mag && other.sampler.mip == tex.sampler.mip;
      if (!lods_alike) continue;
      reads.lod_source[slot] = reads.lod_source[r];
      if (reads_float_path(other.sampler, slot_is_srgb(r)) == reads_float_path(tex.sampler, slot_is_srgb(slot))) {
        reads.plan_source[slot] = reads.plan_source[r];
        break;
      }
    }
  }
}

// The plans of the quads of quad row qy from x = qx0 on, for each slot read, into quad_plans: with
// the quads the row holds, when the range does not cover them, so that both spans of the row find
// theirs (read_plans: qx0 is a multiple of 4 and the count even, so that quad i's partner is i ^ 1).
void plan_quad_row(const SetupTriangle& t, const InputSpan<float>& in, const bool (&read)[kTextureSlots],
                   const ShadeStaging& wide, MaterialReads& reads, int qy, int qx0, int quads) {
  MaterialReads::QuadRow& row = reads.quad_row;
  if (row.qy == qy) {
    const int end = std::max(qx0 + 2 * quads, row.qx0 + 2 * row.quads);
    qx0 = std::min(qx0, row.qx0), quads = (end - qx0) / 2;
  }
  row = {qy, qx0, quads};
  for (int slot = 0; slot < kTextureSlots; ++slot) {
    if (!read[slot] || reads.plan_source[slot] != slot) continue;
    std::vector<QuadLod>& lods = reads.lods[reads.lod_source[slot]];
    if (reads.lod_source[slot] == slot) {
      if (lods.size() < std::size_t(quads) + MaterialReads::kRoom) lods.resize(std::size_t(quads) + MaterialReads::kRoom);
      quad_lods(t, in, slot, wide, qx0, qy, quads, lods.data());
    }
    std::vector<ReadPlan>& plans = reads.quad_plans[slot];
    std::vector<std::int32_t>& until = reads.alike_until[slot];
    std::vector<float>& fraction = reads.column_fraction[slot];
    if (plans.size() < std::size_t(quads)) plans.resize(std::size_t(quads)), until.resize(std::size_t(quads)), fraction.resize(2 * std::size_t(quads));
    read_plans(in.textures[slot], in.inputs->textures[slot].sampler, slot_is_srgb(slot), lods.data(), quads, plans.data());
    for (std::size_t q = std::size_t(quads); q-- > 0;) {
      until[q] = q + 1 < std::size_t(quads) && plans[q].alike(plans[q + 1]) ? until[q + 1] : std::int32_t(q + 1);
      fraction[2 * q] = fraction[2 * q + 1] = plans[q].fraction;
    }
  }
}

// Slot `slot`'s plan for each of the span's pixels [from, to) of `reads`, from its quad row's
// plans (plan_quad_row), kept as runs of alike plans.
void plan_slot_reads(int slot, MaterialReads& reads, int from, int to, int x0) {
  const std::int32_t* in_span = reads.in_span.data();
  std::vector<MaterialReads::Run>& runs = reads.runs[slot];
  float* fraction = reads.fraction[slot].data();
  const int qx0 = reads.quad_row.qx0;
  auto quad_of = [&](int j) { return (((x0 + in_span[j]) & ~1) - qx0) >> 1; };
  const ReadPlan* plans = reads.quad_plans[slot].data();
  const int first = quad_of(from), last = quad_of(to - 1);
  if (reads.alike_until[slot][std::size_t(first)] > last) {
    // The span's quads alike, as a triangle's are but where its LOD crosses a level: one run, and
    // the fractions only where they are read (SampleRun: with mip_lerp).
    if (runs.empty() || !plans[first].alike(runs.back().plan)) runs.push_back({from, plans[first]});
    if (!plans[first].mip_lerp) return;
    const float* column = reads.column_fraction[slot].data() + (x0 - qx0);
    if (in_span[to - 1] - in_span[from] == to - 1 - from)  // every pixel between passed
      std::memcpy(fraction + from, column + in_span[from], sizeof(float) * std::size_t(to - from));
    else
      for (int j = from; j < to; ++j) fraction[j] = column[in_span[j]];
    return;
  }
  const ReadPlan* plan = nullptr;
  for (int j = from, planned = -1; j < to; ++j) {
    const int q = quad_of(j);
    if (q != planned) {
      plan = &plans[q], planned = q;
      if (runs.empty() || !plan->alike(runs.back().plan)) runs.push_back({j, *plan});
    }
    fraction[j] = plan->fraction;
  }
}

// The plans of a span's staged pixels [from, to) (row y from x0 on): its quad row's, and each
// slot's per pixel.
void plan_span_reads(const SetupTriangle& t, const InputSpan<float>& in, const bool (&read)[kTextureSlots],
                     const ShadeStaging& wide, MaterialReads& reads, int x0, int y, int from, int to) {
  // The quads from the first pixel's 4x2 block to the last pixel's, an even number.
  const int qx0 = (x0 + reads.in_span[from]) & ~3;
  const int quads = ((((x0 + reads.in_span[to - 1]) & ~1) - qx0) / 2 + 2) & ~1;
  if (reads.quad_row.qy < 0) find_twins(in, read, reads);  // the triangle's first quad row
  if (!reads.quad_row.holds(y & ~1, qx0, quads)) plan_quad_row(t, in, read, wide, reads, y & ~1, qx0, quads);
  for (int slot = 0; slot < kTextureSlots; ++slot)
    if (read[slot] && reads.plan_source[slot] == slot) plan_slot_reads(slot, reads, from, to, x0);
}

// Slot `slot`'s reads of the pixels `reads` holds, a run of pixels of alike plans at a time (across
// the triangle's spans) by the wide reads.
void read_slot_batch(const InputSpan<float>& in, int slot, const ShadeStaging& wide, MaterialReads& reads) {
  const InputTexture& tex = in.inputs->textures[slot];
  const TextureView& view = in.textures[slot];
  const bool srgb = slot_is_srgb(slot);
  const int k = kTexcoordVarying[tex.texcoord];
  const float *s = reads.varying[MaterialReads::kInputs + k].data(), *tt = reads.varying[MaterialReads::kInputs + k + 1].data();
  float* const out[4] = {reads.texel[slot][0].data(), reads.texel[slot][1].data(), reads.texel[slot][2].data(),
                         reads.texel[slot][3].data()};
  const float* fraction = reads.fraction[reads.plan_source[slot]].data();
  const std::vector<MaterialReads::Run>& runs = reads.runs[reads.plan_source[slot]];
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const int from = runs[r].from, to = r + 1 < runs.size() ? runs[r + 1].from : reads.count;
    float* const at[4] = {out[0] + from, out[1] + from, out[2] + from, out[3] + from};
    wide.sample_run(view, tex.sampler, srgb, runs[r].plan, s + from, tt + from, fraction + from, to - from, at);
  }
}

// The varyings of the span's pixels [from, count) of `reads`, from the triangle's planes as the
// lambda in shade_inputs_span evaluates them (plane, plane-noperspective and gouraud), by the wide
// kernel. gouraud's light sums are the face's (gouraud_colour): the front's in the normal and
// position planes' places, the back's in the inputs' (vertex_lighting.h); only those are
// evaluated, into reads.light_sums, which CoarseMaterialColours weighs as it weighs rate:N's.
void plane_varyings(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in, const int* used,
                    int used_count, int from, int x0, int y, const ShadeStaging& wide, MaterialReads& reads) {
  MaterialPlanes planes;
  planes.oow = t.oow, planes.perspective = in.perspective;
  auto plane = [&](std::vector<float>& out, const PlaneT<float>& p) {
    planes.plane[planes.count] = p;
    planes.out[planes.count++] = out.data();
  };
  static_assert(kBackSpecularVarying == kBackDiffuseVarying + 3);  // L_d xyz then L_s xyz, as light_sums holds them
  const bool sums = ctx.lit_vertices, back = sums && ctx.flip_normal;
  for (int k = 0; k < 6 && !back; ++k) plane(sums ? reads.light_sums[k] : reads.varying[std::size_t(k)], t.varying[k]);
  for (const int k : std::span(used, std::size_t(used_count))) {
    const bool back_sum = sums && k >= kBackDiffuseVarying && k < kBackSpecularVarying + 3;
    if (!back_sum) plane(reads.varying[std::size_t(MaterialReads::kInputs + k)], in.triangle->plane[k]);
    else if (back) plane(reads.light_sums[k - kBackDiffuseVarying], in.triangle->plane[k]);
  }
  wide.material_plane_varyings(planes, x0, y, from, reads);
}

// alphaMode MASK (base.a < alpha_cutoff, phong.frag's discard): a discarded pixel's index becomes -1;
// the others' depths (unless written as they passed: depth_at_staging) and ids (of triangle t,
// where the frame records them: then the pixels are its) are written, and their base alphas kept
// for a blend.
void alpha_test_and_write(const SetupTriangle* t, const MaterialInputs& m, bool base_read, Image& frame, MaterialReads& reads) {
  const bool ids = !frame.primitive.empty(), depths = !reads.depth_at_staging;
  const float* texel_alpha = reads.texel[kBaseColour][3].data();
  const float* colour_alpha = reads.varying[MaterialReads::kInputs + kColourVarying + 3].data();
  // Locals, not the members: a store to alpha[] or pixel[] could be one to a vector's pointer for
  // all the compiler knows, which it then reloaded every pixel (a third of this loop's samples, VC).
  const float factor = m.factor.a, cutoff = m.alpha_cutoff, *depth = reads.depth.data();
  const bool colour = reads.colour;
  float *alpha_out = reads.alpha.data(), *frame_depth = frame.depth.data();
  std::int32_t* pixel = reads.pixel.data();
  const std::size_t count = std::size_t(reads.count);
  for (std::size_t j = 0; j < count; ++j) {
    const float base_alpha = factor * (base_read ? texel_alpha[j] : 1.0f);
    const float alpha = colour ? base_alpha * colour_alpha[j] : base_alpha;  // phong.frag's order
    alpha_out[j] = alpha;
    if (alpha < cutoff) {
      pixel[j] = -1;
      continue;
    }
    const std::size_t at = std::size_t(pixel[j]);
    if (depths) frame_depth[at] = depth[j];
    if (ids) frame.primitive[at] = {t->primitive, std::uint32_t(t->instance)};
  }
}

// The textures a draw reads (a slot without levels is not read).
void slots_read(const InputSpan<float>& in, bool (&read)[kTextureSlots]) {
  for (int slot = 0; slot < kTextureSlots; ++slot) read[slot] = !in.textures[slot].levels.empty();
}

// The deferred pixels (MaterialReads: a triangle's, or a draw's triangles' of one facing), shaded a
// stage at a time: each texture's reads, the alpha test and the depth writes, the coefficients
// (MaterialCoefficients), the lighting and the writes (write_staged). `t`: their triangle, where
// they are one triangle's (null where they wait across triangles: no ids are recorded then).
void flush_deferred(const ShadeContext& ctx, const SetupTriangle* t, const InputSpan<float>& in, Image& frame) {
  ShadeStaging& wide = *in.wide;
  MaterialReads& reads = wide.material_reads;
  if (reads.count == 0) return;
  const MaterialInputs& m = *in.inputs;
  bool read[kTextureSlots];
  slots_read(in, read);
  for (int slot = 0; slot < kTextureSlots; ++slot)
    if (read[slot]) read_slot_batch(in, slot, wide, reads);
  for (std::vector<MaterialReads::Run>& runs : reads.runs) runs.clear();
  alpha_test_and_write(t, m, read[kBaseColour], frame, reads);
  wide.material_pixels.reserve(std::size_t(reads.count));
  wide.material_coefficients(m, read, ctx.flip_normal, reads, wide.material_pixels);
  reads.count = 0;
  write_staged(ctx, wide, frame, m.blend ? reads.alpha.data() : nullptr, reads.staged_sums ? &reads : nullptr);
}

// Whether a triangle's deferred pixels (in.triangle's) may wait with its draw's next triangles (MaterialReads,
// depth_at_staging): its depths can be written as its pixels pass, before their reads, since none
// is discarded (not MASK: a cutoff of -1, phong.frag's; a base alpha factor * texel * colour of at
// least about -1e-7, the vertex colours' alphas not negative, which the interpolation keeps
// within a rounding of their range), none blends over the frame, and every pixel of the draw is
// deferred (no bounds; rate:N's coarse spans and gouraud's too), so that no colour lands out of
// order; nor are ids recorded, which are a triangle's.
bool waits_across(const InputSpan<float>& in, const Image& frame) {
  const MaterialInputs& m = *in.inputs;
  if (!draws_deferred(in, frame) || !frame.primitive.empty() || m.blend) return false;
  const TriangleInputsT<float>& v = *in.triangle;
  constexpr int kAlpha = kColourVarying + 3;
  return m.alpha_cutoff < -0.5f && m.factor.a >= 0.0f && v.at[0].v[kAlpha] >= 0.0f && v.at[1].v[kAlpha] >= 0.0f &&
         v.at[2].v[kAlpha] >= 0.0f;
}

}  // namespace

bool draws_deferred(const InputSpan<float>& in, const Image& frame) {
  return in.wide && in.wide->light_material && in.wide->sample_run && frame.error_bound_lsb.empty() && !in.inputs->unlit;
}

// A span whose pixels are shaded a stage at a time (shade_inputs_span: the float renderer without
// bounds, lit at every pixel, on a wide target), with the triangle's other spans: its depth test and
// varyings (from the planes, or a span model's from t_w, a vector at a time) now, and each
// texture's plan per pixel; the rest when the triangle ends (shade_inputs_end_triangle), or where
// its pixels wait across triangles before another draw's or facing's (shade_inputs_flush_pending),
// or when the batch is full (flush_deferred). The per-pixel code's values, each stage's wide kernel held to it bit for bit.

namespace {

// Room in the batch for `count` more pixels of triangle t (its staged pixels shaded first where
// they would not fit, or where they are lit the other way: `sums`, MaterialReads::staged_sums):
// where the new pixels begin.
int open_batch(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in, int count, bool sums,
               Image& frame) {
  MaterialReads& reads = in.wide->material_reads;
  if (reads.count > 0 && (reads.count + count > MaterialReads::kBatch || reads.staged_sums != sums))
    flush_deferred(ctx, &t, in, frame);
  reads.staged_sums = sums;
  reads.colour = in.used->colour;
  reads.reserve(std::size_t(reads.count + count));
  return reads.count;
}

}  // namespace

void stage_deferred(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                    const InputSpan<float>& in, const bool (&read)[kTextureSlots], const int* used, int used_count,
                    const float* tw, int x0, int count, int y, Image& frame, const CoarseSums* coarse) {
  ShadeStaging& wide = *in.wide;
  MaterialReads& reads = wide.material_reads;
  const bool sums = coarse != nullptr || ctx.lit_vertices;  // its pixels take staged light sums, not a lighting
  const int from = open_batch(ctx, t, in, count, sums, frame);
  // The passing pixels; their depths now where they wait across triangles, else after the alpha test.
  wide.material_depth_test(t, frame, x0, count, y, reads.depth_at_staging, reads);
  if (reads.count == from) return;
  if (ctx.varyings != VaryingPlanes::None) {
    plane_varyings(ctx, t, in, used, used_count, from, x0, y, wide, reads);
  } else {
    MaterialSpanEnds ends;
    auto end = [&](int k, float start, float change) {
      ends.start[k] = start, ends.change[k] = change;
      ends.used[ends.used_count++] = k;
    };
    // A coarse span's pixels take their light sums from its points, not a lighting of their own:
    // no normal or position.
    const Vec3<float> dn = b.normal - a.normal, dp = b.position - a.position;
    for (int c = 0; c < 3 && !coarse; ++c) {
      end(MaterialReads::kNormal + c, a.normal[c], dn[c]);
      end(MaterialReads::kPosition + c, a.position[c], dp[c]);
    }
    for (const int k : std::span(used, std::size_t(used_count))) end(MaterialReads::kInputs + k, in.a.v[k], in.b.v[k] - in.a.v[k]);
    if (!coarse && in.inline_tw != InlineTw::None) {
      ends.tw_inline = in.inline_tw;
      ends.offset0 = in.offset0, ends.inv_length = in.inv_length, ends.oow_a = a.oow, ends.oow_b = b.oow;
    }
    wide.material_varyings(ends, tw, count, from, reads);
    if (coarse) wide.coarse_span_sums(*coarse, tw, count, from, reads);
  }
  plan_span_reads(t, in, read, wide, reads, x0, y, from, reads.count);
}

void stage_deferred_rows(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in,
                         const RowSpan<float>* spans, Image& frame) {
  ShadeStaging& wide = *in.wide;
  MaterialReads& reads = wide.material_reads;
  MaterialRows& rows = wide.material_row_table;
  rows.used_count = 0;
  for (int c = 0; c < 6; ++c) rows.used[rows.used_count++] = c;  // normal xyz, position xyz
  for (const int k : std::span(in.used->k, std::size_t(in.used->count))) rows.used[rows.used_count++] = MaterialReads::kInputs + k;
  rows.tw = in.inline_tw;
  const int from = open_batch(ctx, t, in, rows.pixels, false, frame);
  wide.material_rows(t, rows, frame, reads.depth_at_staging, reads);
  bool read[kTextureSlots];
  slots_read(in, read);
  const std::int32_t* row = reads.row.data();
  for (int j = from; j < reads.count;) {  // each row's pixels that passed, and their plans
    int to = j + 1;
    while (to < reads.count && row[to] == row[j]) ++to;
    const RowSpan<float>& span = spans[row[j]];
    plan_span_reads(t, in, read, wide, reads, span.px.x0, span.y, j, to);
    j = to;
  }
}

void shade_inputs_begin_triangle(const ShadeContext& ctx, const InputSpan<float>& in, Image& frame) {
  if (!in.wide) return;
  MaterialReads& reads = in.wide->material_reads;
  const bool across = waits_across(in, frame);
  if (reads.count > 0 && !(across && reads.pending_in.inputs == in.inputs && reads.pending_ctx.flip_normal == ctx.flip_normal))
    shade_inputs_flush_pending(*in.wide, frame);
  reads.depth_at_staging = across;
  // What a flush reads of them (the draw's inputs, textures and staging), not the triangle's.
  reads.pending_ctx = ctx, reads.pending_in = in;
  reads.pending_in.triangle = nullptr, reads.pending_in.used = nullptr;
}

void shade_inputs_end_triangle(const ShadeContext& ctx, const SetupTriangle& t, const InputSpan<float>& in, Image& frame) {
  if (!in.wide) return;
  MaterialReads& reads = in.wide->material_reads;
  if (reads.count > 0 && !reads.depth_at_staging) flush_deferred(ctx, &t, in, frame);
  reads.forget_quad_row();  // the next triangle's quads have their own LODs
}

void shade_inputs_flush_pending(ShadeStaging& staging, Image& frame) {
  MaterialReads& reads = staging.material_reads;
  if (reads.count > 0) flush_deferred(reads.pending_ctx, nullptr, reads.pending_in, frame);
}

}  // namespace pcphong
