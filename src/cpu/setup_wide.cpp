// Set-up's wide filter: the tests of snapped_triangle (setup.cpp) that drop a triangle whatever the
// thread's share (zero snapped area, a back face under CullMode::Back, no pixel centre in its box,
// none covered in a box of at most four), and in_another_band's, eight triangles at a time in
// 32-bit lanes, branch-free. On every triangle it decides, its answer is that of set-up's scalar
// code, the specification (test_raster.cpp holds them equal): set-up drops what it drops, and does
// not search the box of one it keeps for a covered centre again. On scenes of sub-pixel triangles
// these tests are most of set-up's work, and their branches were the ones the processor
// mispredicted: MetalRoughSpheresNoTextures at 1080p, one thread, 645.0 M -> 601.5 M instructions
// a frame and 3.42 M -> 1.81 M mispredicted branches (callgrind --branch-sim=yes).
#include "cpu/setup.h"

#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

// The lane helpers below return vectors (and take them by reference) and are always inlined: no
// call passes one, and GCC's warning that a call would pass it differently without AVX does not
// apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace pcphong {
namespace {

using Lanes = std::int32_t __attribute__((vector_size(4 * kFilterBlock)));

// A lane's vertices relative to its triangle's lowest corner are clamped to kExtent, so that
// every product and sum below stays within 32 bits (at most 2^30) in every lane; a lane whose
// extent reaches kExtent (64 px) is not decided, and its results are not used.
constexpr std::int32_t kExtent = 1 << 14;

[[gnu::always_inline]] inline Lanes min(const Lanes& a, const Lanes& b) { return a < b ? a : b; }
[[gnu::always_inline]] inline Lanes max(const Lanes& a, const Lanes& b) { return a > b ? a : b; }

// The snapped vertices of eight triangles, vertex j of triangle t in lane t of x[j], y[j].
struct Block {
  Lanes x[3], y[3];
};

// Lane by lane, in any build.
[[gnu::always_inline]] inline Block load_lanes(const std::uint32_t* indices, const SnappedVertex* snapped) {
  Block b;
  for (int t = 0; t < kFilterBlock; ++t)
    for (int j = 0; j < 3; ++j) {
      const SnappedVertex& s = snapped[indices[3 * t + j]];
      b.x[j][t] = s.x;
      b.y[j][t] = s.y;
    }
  return b;
}

// Bit t set where lane t of a comparison's result is set (all ones).
[[gnu::always_inline]] inline std::uint32_t lanes(const Lanes& m) {
  std::uint32_t bits = 0;
  for (int t = 0; t < kFilterBlock; ++t) bits |= std::uint32_t(m[t] & 1) << t;
  return bits;
}
constexpr std::uint32_t all_lanes = (1u << kFilterBlock) - 1;

// The three vertices of triangle t, relative to its lowest corner, clamped to kExtent.
struct Corners {
  Lanes x[3], y[3];
};

// Whether each triangle covers one of the centres of its box (centre_box, setup.cpp) of w x h
// centres, for w h <= 4: the centres covers_a_centre tests, row by row from (cx, cy), the first
// centre relative to the lowest corner. The edges are counter-clockwise (reversed where `ccw` is
// 0: the same lines, negated), with llvmpipe's tie rule as make_edge sets its bias.
[[gnu::always_inline]] inline Lanes covers_a_centre(const Corners& c, const Lanes& ccw, const Lanes& cx,
                                                    const Lanes& cy, const Lanes& w, const Lanes& count) {
  const Lanes zero = {}, one = zero + 1, two = zero + 2, three = zero + 3;
  // Centre k as the offsets (i, j) from the first, row-major over w columns.
  const Lanes is[4] = {zero, w >= 2 ? one : zero, w >= 3 ? two : zero, w == 4 ? three : (w == 2 ? one : zero)};
  const Lanes js[4] = {zero, w >= 2 ? zero : one, w >= 3 ? zero : (w == 2 ? one : two),
                       w == 4 ? zero : (w == 2 ? one : three)};
  Lanes inside[4] = {zero - 1, zero - 1, zero - 1, zero - 1};
  for (int e = 0; e < 3; ++e) {
    const int q = e == 2 ? 0 : e + 1;
    const Lanes dx = ccw ? c.x[q] - c.x[e] : c.x[e] - c.x[q], dy = ccw ? c.y[q] - c.y[e] : c.y[e] - c.y[q];
    // E(X, Y) = dx (Y - p.y) - dy (X - p.x); a centre on the edge is covered when the inward
    // normal (-dy, dx) has -dy > 0, or -dy == 0 and dx > 0: bias 0, else -1 (Edge::bias).
    const Lanes first = dx * (cy - c.y[e]) - dy * (cx - c.x[e]);
    const Lanes bias = ~((dy < 0) | ((dy == 0) & (dx > 0)));
    for (int k = 0; k < 4; ++k) inside[k] &= first + dx * (js[k] << 8) - dy * (is[k] << 8) + bias >= 0;
  }
  return inside[0] | (inside[1] & (count >= 2)) | (inside[2] & (count >= 3)) | (inside[3] & (count >= 4));
}

// snapped_triangle's share-free tests on a block.
[[gnu::always_inline]] inline FilterResult filter_block(const Block& in, bool mirrored, CullMode cull,
                                                        FilterShare share) {
  Block b = in;
  const Lanes zero = {};
  Lanes all_inside = zero - 1;
  for (int j = 0; j < 3; ++j) all_inside &= b.x[j] != kNotSnapped;
  for (int j = 0; j < 3; ++j) {  // a vertex outside counts as 0, so that nothing below overflows
    b.x[j] = all_inside ? b.x[j] : zero;
    b.y[j] = all_inside ? b.y[j] : zero;
  }
  // First in_another_band (setup.cpp): every vertex's row floor(y / 256) in band b of the share's
  // first 64, and the share does not own b. On two threads whole blocks of a mesh lie in the
  // other thread's bands, and they end here.
  Lanes band[3];
  for (int j = 0; j < 3; ++j) band[j] = max(b.y[j] >> 8, zero) >> share.band_shift;
  const Lanes one_band = (band[0] == band[1]) & (band[1] == band[2]) & (band[0] < 64);
  const Lanes owned_word = band[0] < 32 ? zero + std::int32_t(std::uint32_t(share.owned))
                                        : zero + std::int32_t(std::uint32_t(share.owned >> 32));
  const Lanes elsewhere = all_inside & one_band & (((owned_word >> (band[0] & 31)) & 1) == 0);
  if (lanes(elsewhere) == all_lanes) return {0, 0};
  const Lanes mx = min(min(b.x[0], b.x[1]), b.x[2]), my = min(min(b.y[0], b.y[1]), b.y[2]);
  const Lanes hx = max(max(b.x[0], b.x[1]), b.x[2]), hy = max(max(b.y[0], b.y[1]), b.y[2]);
  const Lanes decided = all_inside & (hx - mx < kExtent) & (hy - my < kExtent);
  Corners c;
  for (int j = 0; j < 3; ++j) {
    c.x[j] = min(b.x[j] - mx, zero + kExtent);
    c.y[j] = min(b.y[j] - my, zero + kExtent);
  }
  const Lanes area = (c.x[1] - c.x[0]) * (c.y[2] - c.y[0]) - (c.x[2] - c.x[0]) * (c.y[1] - c.y[0]);
  const Lanes ccw = area > 0;
  // centre_box: the centres ceil(lo / 256) .. floor(hi / 256), by arithmetic shifts.
  const Lanes x0 = -((-mx) >> 8), x1 = hx >> 8, y0 = -((-my) >> 8), y1 = hy >> 8;
  const Lanes w = x1 - x0 + 1, h = y1 - y0 + 1;
  const Lanes count = min(w, zero + 5) * min(h, zero + 5);  // w h when at most 4
  Lanes dropped = (area == 0) | (w <= 0) | (h <= 0);
  if (cull == CullMode::Back) dropped |= mirrored ? ccw : ~ccw;  // not front-facing
  const Lanes tested = count <= 4;
  dropped |= tested & ~covers_a_centre(c, ccw, (x0 << 8) - mx, (y0 << 8) - my, w, count);
  const Lanes kept = ~(decided & dropped) & ~elsewhere;
  return {lanes(decided), lanes(kept)};
}

FilterResult filter_lanes(const std::uint32_t* indices, const SnappedVertex* snapped, bool mirrored, CullMode cull,
                          FilterShare share) {
  return filter_block(load_lanes(indices, snapped), mirrored, cull, share);
}

#if defined(__x86_64__)
// Built for AVX2: eight lanes a register, a 32-bit multiply an instruction, and the vertices
// fetched by gathers, whose indices are signed 32-bit (a mesh's vertex indices are below 2^31).
[[gnu::target("avx2")]] FilterResult filter_avx2(const std::uint32_t* indices, const SnappedVertex* snapped,
                                                 bool mirrored, CullMode cull, FilterShare share) {
  // The 24 indices in three loads, dealt out to vertex j's lanes (index 3 t + j) by permutes and
  // blends: element 3 t + j lies in load (3 t + j) / 8.
  const __m256i* in = reinterpret_cast<const __m256i*>(indices);
  const __m256i l0 = _mm256_loadu_si256(in), l1 = _mm256_loadu_si256(in + 1), l2 = _mm256_loadu_si256(in + 2);
  const __m256i at[3] = {
      _mm256_blend_epi32(_mm256_blend_epi32(_mm256_permutevar8x32_epi32(l0, _mm256_setr_epi32(0, 3, 6, 0, 0, 0, 0, 0)),
                                            _mm256_permutevar8x32_epi32(l1, _mm256_setr_epi32(0, 0, 0, 1, 4, 7, 0, 0)), 0x38),
                         _mm256_permutevar8x32_epi32(l2, _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 2, 5)), 0xC0),
      _mm256_blend_epi32(_mm256_blend_epi32(_mm256_permutevar8x32_epi32(l0, _mm256_setr_epi32(1, 4, 7, 0, 0, 0, 0, 0)),
                                            _mm256_permutevar8x32_epi32(l1, _mm256_setr_epi32(0, 0, 0, 2, 5, 0, 0, 0)), 0x18),
                         _mm256_permutevar8x32_epi32(l2, _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 3, 6)), 0xE0),
      _mm256_blend_epi32(_mm256_blend_epi32(_mm256_permutevar8x32_epi32(l0, _mm256_setr_epi32(2, 5, 0, 0, 0, 0, 0, 0)),
                                            _mm256_permutevar8x32_epi32(l1, _mm256_setr_epi32(0, 0, 0, 3, 6, 0, 0, 0)), 0x1C),
                         _mm256_permutevar8x32_epi32(l2, _mm256_setr_epi32(0, 0, 0, 0, 0, 1, 4, 7)), 0xE0)};
  // Each vertex's (x, y) by one 8-byte gather, four vertices a gather, and then x and y apart.
  const long long* xy64 = reinterpret_cast<const long long*>(snapped);
  const __m256i apart = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  Block b;
  for (int j = 0; j < 3; ++j) {
    const __m256i lo = _mm256_permutevar8x32_epi32(_mm256_i32gather_epi64(xy64, _mm256_castsi256_si128(at[j]), 8), apart);
    const __m256i hi = _mm256_permutevar8x32_epi32(_mm256_i32gather_epi64(xy64, _mm256_extracti128_si256(at[j], 1), 8), apart);
    b.x[j] = Lanes(_mm256_permute2x128_si256(lo, hi, 0x20));
    b.y[j] = Lanes(_mm256_permute2x128_si256(lo, hi, 0x31));
  }
  return filter_block(b, mirrored, cull, share);
}
#endif

}  // namespace

SetupFilter setup_filter_for(const std::string& simd_target) {
  if (simd_target == "scalar") return nullptr;
#if defined(__x86_64__)
  if (simd_target == "avx2" || simd_target == "avx3") return filter_avx2;
#endif
  return filter_lanes;
}

}  // namespace pcphong
