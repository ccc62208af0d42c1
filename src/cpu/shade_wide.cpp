// The wide shade kernel: shade.cpp and core/lighting.cpp, operation by operation, on vectors of
// pixels. Every step is the scalar step: separate rounded multiplies and adds where the scalar
// code has them, MulAdd (an FMA on AVX2 and AVX-512) exactly where it calls std::fma, std::max
// and std::clamp written with their own comparisons (their NaN rules differ from max/min
// instructions). Written once; compiled for each target by Highway's foreach_target.
// Only the targets it dispatches to are compiled (and the baseline, which Highway always builds):
// each costs a compilation of the whole kernel.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_SSE4 | HWY_AVX3_DL)
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/shade_wide.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/cache_control.h>
#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <bit>
#include <span>
#include <cfloat>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "core/lighting.h"
#include "core/shader_math.h"
#include "cpu/shade_wide.h"
#include "cpu/texture_sample.h"
#include "cpu/vertex_lighting.h"

// The kernel is compiled for the targets it dispatches to (compiled_targets below) and for no
// other: Highway also builds its static baseline target, which nothing here calls, and compiling
// the kernel for it cost a third of this file's time (and under the sanitizers most of it).
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
HWY_BEFORE_NAMESPACE();
namespace pcphong {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

struct V3 {
  V x, y, z;
};

// The lanes of m as bits, lane 0 the lowest.
HWY_INLINE std::uint64_t MaskBits(M m) {
  HWY_ALIGN std::uint8_t bytes[8] = {};
  hn::StoreMaskBits(D(), m, bytes);
  std::uint64_t bits = 0;
  std::memcpy(&bits, bytes, sizeof bits);
  return bits;
}

#include "cpu/shade_wide_light-inl.h"  // NOLINT(build/include)

HWY_INLINE V PlaneAt(const PlaneT<float>& pl, V x, V y) {
  const D d;
  return hn::MulAdd(hn::Set(d, pl.dady), y, hn::MulAdd(hn::Set(d, pl.dadx), x, hn::Set(d, pl.a0)));
}

// to_unorm8 (core/image.cpp) of each lane: 0 unless v > 0 (NaN too), then rint(min(v, 1) * 255),
// rounded as to_unorm8 rounds it: adding 2^23 to a value in [0, 255] leaves its nearest integer,
// ties to even, in the sum's low mantissa bits. No float-to-int conversion, whose
// overflow fix-up (Highway's ConvertTo) cost three more operations a channel (perf, rate:8 on
// horizon: the packing was the pixel loop's hottest part).
HWY_INLINE hn::Vec<DI> Unorm8(V v) {
  const D d;
  const DI di;
  const V clamped = hn::IfThenElseZero(hn::Gt(v, hn::Zero(d)), hn::Min(v, hn::Set(d, 1.0f)));
  const V biased = hn::Add(hn::Mul(clamped, hn::Set(d, 255.0f)), hn::Set(d, 8388608.0f));  // 2^23
  return hn::And(hn::BitCast(di, biased), hn::Set(di, 0xff));
}

// The RGBA8 pixels of colour c with alpha 1, as one little-endian 32-bit word each (Rgba8).
HWY_INLINE hn::Vec<DI> PackRgba8(const V3& c) {
  const DI di;
  const auto rg = hn::Or(Unorm8(c.x), hn::ShiftLeft<8>(Unorm8(c.y)));
  return hn::Or(hn::Or(rg, hn::ShiftLeft<16>(Unorm8(c.z))), hn::Set(di, int32_t(0xff000000u)));
}

// The four channels of RGBA8 pixels, each one little-endian 32-bit word (Rgba8), r first.
struct Rgba8Lanes {
  hn::Vec<DI> c[4];
};
HWY_INLINE Rgba8Lanes UnpackRgba8(hn::Vec<DI> packed) {
  const hn::Vec<DI> byte = hn::Set(DI(), 255);
  return {{hn::And(packed, byte), hn::And(hn::ShiftRight<8>(packed), byte), hn::And(hn::ShiftRight<16>(packed), byte),
           hn::And(hn::ShiftRight<24>(packed), byte)}};
}

// blend_over (shade.cpp) of colour c, its NaN channels 0 (write_staged), by alpha over the RGBA8
// pixels `under` (from_rgba8: each channel / 255), packed as to_rgba8 packs: each channel
// c alpha + dst (1 - alpha), products rounded apart; alpha's own alpha + dst (1 - alpha). A NaN
// result, which blend_over makes 0, Unorm8 makes 0 too.
HWY_INLINE hn::Vec<DI> BlendPackRgba8(const V3& c, hn::Vec<DI> under, V alpha) {
  const D d;
  const V k255 = hn::Set(d, 255.0f), rest = hn::Sub(hn::Set(d, 1.0f), alpha);
  const Rgba8Lanes u = UnpackRgba8(under);
  V dst[4];
  for (int k = 0; k < 4; ++k) dst[k] = hn::Div(hn::ConvertTo(d, u.c[k]), k255);
  const V src[3] = {c.x, c.y, c.z};
  hn::Vec<DI> packed = hn::ShiftLeft<24>(Unorm8(hn::Add(alpha, hn::Mul(dst[3], rest))));
  for (int k = 0; k < 3; ++k) {
    const V colour = hn::IfThenZeroElse(hn::IsNaN(src[k]), src[k]);
    packed = hn::Or(packed, hn::ShiftLeftSame(Unorm8(hn::Add(hn::Mul(colour, alpha), hn::Mul(dst[k], rest))), 8 * k));
  }
  return packed;
}

constexpr int kMaxLanes = HWY_MAX_BYTES / sizeof(float);
static_assert(kMaxLanes <= MaterialRows::kLanes);

// Pixels are lit kLitTogether vectors at a time where as many are at hand (Phong: that many chains
// side by side), both the vectors lit where they stand and the staged pixels. 4 against 1, 2 and 8:
// BM_Frame, Zen 3 AVX2, 2026-12-19 (docs/design.md).
constexpr int kLitTogether = 4;

// f(std::integral_constant<int, K>{}) for K = n (1 <= n <= kLitTogether): the instantiation for as
// many vectors as are at hand.
template <int K = kLitTogether, class F>
HWY_INLINE void ForVectors(int n, const F& f) {
  if constexpr (K > 1) {
    if (n < K) return ForVectors<K - 1>(n, f);
  }
  f(std::integral_constant<int, K>{});
}

// The staging (shade_wide.h) holds the vectors lit together and room for a vector past them.
static_assert(ShadeStaging::kCapacity >= (kLitTogether + 1) * kMaxLanes);
static_assert(ShadeStaging::kHeldLanes >= kLitTogether * kMaxLanes && kMaxLanes <= 16);
static_assert(alignof(ShadeStaging) >= HWY_MAX_BYTES);  // its arrays are loaded as aligned vectors
using Staging = ShadeStaging;

// Each of K vectors of normals normalized (Normalize, as shader_normalize does) and faced, each
// vector's lengths kept at lengths + k * lanes where given (adaptive:TOL's terms).
template <int K>
HWY_INLINE void FacedUnitNormals(V3 (&nrm)[K], bool flip, float* lengths) {
  const D d;
  for (int k = 0; k < K; ++k) {
    const V length = hn::Sqrt(Dot(nrm[k], nrm[k]));
    if (lengths) hn::StoreU(length, d, lengths + std::size_t(k) * hn::Lanes(d));
    nrm[k] = Scale(nrm[k], hn::Div(hn::Set(d, 1.0f), length));
    if (flip) nrm[k] = {hn::Neg(nrm[k].x), hn::Neg(nrm[k].y), hn::Neg(nrm[k].z)};
  }
}

// Normalize and Phong of K vectors of pixels.
// Compiled once for each projection and K, not inlined into each kernel that lights: the
// lighting is most of this file's code, and inlined at every site it made the sanitizer builds of
// ./test compile this file for five minutes.
template <bool kOrtho, int K>
HWY_NOINLINE void Light(const ShadeContext& ctx, V3 (&nrm)[K], const V3 (&pos)[K], V3 (&c)[K],
                        const LightTerms* terms = nullptr) {
  FacedUnitNormals(nrm, ctx.flip_normal, terms ? terms->normal_length + terms->at : nullptr);
  Phong<kOrtho, K>(UniformMaterial{*ctx.material}, *ctx.lights, nrm, pos, c, terms);
}

// Lights the first `n` staged pixels (n <= K vectors' lanes) and writes their colours, in the
// order they were staged.
template <bool kOrtho, int K>
void LightStaged(const Staging& st, const ShadeContext& ctx, Image& frame, int n) {
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  V3 nrm[K], pos[K], c[K];
  for (int k = 0; k < K; ++k) {
    const std::size_t o = std::size_t(k) * lanes;
    nrm[k] = {hn::Load(d, st.v[0] + o), hn::Load(d, st.v[1] + o), hn::Load(d, st.v[2] + o)};
    pos[k] = {hn::Load(d, st.v[3] + o), hn::Load(d, st.v[4] + o), hn::Load(d, st.v[5] + o)};
  }
  Light<kOrtho, K>(ctx, nrm, pos, c);
  if (frame.format == ColourFormat::Unorm8) {
    HWY_ALIGN std::int32_t packed[K * kMaxLanes];
    for (int k = 0; k < K; ++k) hn::Store(PackRgba8(c[k]), di, packed + std::size_t(k) * lanes);
    for (int i = 0; i < n; ++i) std::memcpy(static_cast<void*>(&frame.rgba8[std::size_t(st.pixel[i])]), &packed[i], sizeof(Rgba8));
  } else {
    // Zeroed: GCC cannot see that n is at most K vectors' lanes, which the stores fill.
    HWY_ALIGN float r[K * kMaxLanes] = {}, g[K * kMaxLanes] = {}, b[K * kMaxLanes] = {};
    for (int k = 0; k < K; ++k) {
      const std::size_t o = std::size_t(k) * lanes;
      hn::Store(c[k].x, d, r + o);
      hn::Store(c[k].y, d, g + o);
      hn::Store(c[k].z, d, b + o);
    }
    for (int i = 0; i < n; ++i) frame.rgba[std::size_t(st.pixel[i])] = glm::vec4(r[i], g[i], b[i], 1.0f);
  }
}

// Lights the first `n` staged pixels (0 < n <= kLitTogether vectors' lanes), as many vectors as
// they fill.
template <bool kOrtho>
void LightStagedPixels(const Staging& st, const ShadeContext& ctx, Image& frame, int n) {
  const int lanes = int(hn::Lanes(D()));
  ForVectors((n + lanes - 1) / lanes, [&](auto k) { LightStaged<kOrtho, decltype(k)::value>(st, ctx, frame, n); });
}

// Holds a vector of contiguous pixels from `at`, whose lanes in `pass` are to be lit where they
// stand, until kLitTogether are at hand (ShadeStaging::held).
HWY_INLINE void Hold(Staging& st, const V3& nrm, const V3& pos, M pass, std::size_t at) {
  const D d;
  const DI di;
  const std::size_t o = std::size_t(st.holding) * hn::Lanes(d);
  const V vary[6] = {nrm.x, nrm.y, nrm.z, pos.x, pos.y, pos.z};
  for (int k = 0; k < 6; ++k) hn::Store(vary[k], d, st.held[k] + o);
  hn::Store(hn::VecFromMask(di, hn::RebindMask(di, pass)), di, st.held_pass + o);
  st.held_at[st.holding++] = at;
}

// Lights the K held vectors and writes their colours, in the order they were held.
template <bool kOrtho, int K>
void LightHeldVectors(const Staging& st, Image& frame) {
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  V3 nrm[K], pos[K], c[K];
  for (int k = 0; k < K; ++k) {
    const std::size_t o = std::size_t(k) * lanes;
    nrm[k] = {hn::Load(d, st.held[0] + o), hn::Load(d, st.held[1] + o), hn::Load(d, st.held[2] + o)};
    pos[k] = {hn::Load(d, st.held[3] + o), hn::Load(d, st.held[4] + o), hn::Load(d, st.held[5] + o)};
  }
  Light<kOrtho, K>(st.ctx, nrm, pos, c);
  for (int k = 0; k < K; ++k) {
    const std::size_t o = std::size_t(k) * lanes, at = st.held_at[k];
    const auto pass = hn::MaskFromVec(hn::Load(di, st.held_pass + o));
    if (frame.format == ColourFormat::Unorm8) {
      hn::BlendedStore(PackRgba8(c[k]), pass, di, reinterpret_cast<std::int32_t*>(&frame.rgba8[at]));
      continue;
    }
    HWY_ALIGN float r[kMaxLanes], g[kMaxLanes], b[kMaxLanes];
    hn::Store(c[k].x, d, r);
    hn::Store(c[k].y, d, g);
    hn::Store(c[k].z, d, b);
    for (std::uint64_t bits = MaskBits(hn::RebindMask(d, pass)); bits != 0; bits &= bits - 1) {
      const int i = __builtin_ctzll(bits);
      frame.rgba[at + std::size_t(i)] = glm::vec4(r[i], g[i], b[i], 1.0f);
    }
  }
}

// Lights the held vectors, however many (the staging's lighting, st.ctx, is theirs).
template <bool kOrtho>
HWY_INLINE void LightHeld(Staging& st, Image& frame) {
  if (st.holding == 0) return;
  ForVectors(st.holding, [&](auto k) { LightHeldVectors<kOrtho, decltype(k)::value>(st, frame); });
  st.holding = 0;
}

// Lights the staging's first kLitTogether vectors of staged pixels, once they are full: the held
// vectors first, whose pixels came earlier (ShadeStaging).
template <bool kOrtho>
HWY_INLINE void LightFullStaging(Staging& st, Image& frame) {
  LightHeld<kOrtho>(st, frame);
  LightStaged<kOrtho, kLitTogether>(st, st.ctx, frame, kLitTogether * int(hn::Lanes(D())));
}

// Image::clear of pixels [begin, end) of a frame drawn without coverage (Image::covered), with the
// target's widest stores: colour zero bytes (memset), depth 1.0f a vector at a time. A 1080p frame
// that stays in the cache cleared in 0.30–0.34 ms so against 0.41–0.53 ms with the baseline
// build's 16-byte stores (this machine, 2026-12-17), and that is 15 % of a Duck frame.
void ClearWide(Image& frame, std::size_t begin, std::size_t end) {
  const D d;
  const std::size_t n = end - begin;
  if (frame.format == ColourFormat::Float) std::memset(static_cast<void*>(frame.rgba.data() + begin), 0, n * sizeof(glm::vec4));
  else std::memset(static_cast<void*>(frame.rgba8.data() + begin), 0, n * sizeof(Rgba8));
  float* depth = frame.depth.data() + begin;
  const std::size_t lanes = hn::Lanes(d);
  const V one = hn::Set(d, 1.0f);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) hn::StoreU(one, d, depth + i);
  for (; i < n; ++i) depth[i] = 1.0f;
}

// Stores `value` to out[0, n): whole 64-byte lines with non-temporal stores (past the cache,
// without reading the lines first), plain stores to the part-lines at either end. A part-line
// streamed is written to memory as a part: a frame cleared so, a row in three pieces, took 3.2 ms
// against 0.7 ms in whole lines (microbenchmark, this Zen 3, 2026-12-19).
template <class DV>
HWY_INLINE void StreamFill(DV d, hn::TFromD<DV> value, hn::TFromD<DV>* out, std::size_t n) {
  constexpr std::size_t kLine = 64 / sizeof(value);
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i < n && reinterpret_cast<std::uintptr_t>(out + i) % 64 != 0; ++i) out[i] = value;
  const auto v = hn::Set(d, value);
  for (; i + kLine <= n; i += kLine)
    for (std::size_t k = 0; k < kLine; k += lanes) hn::Stream(v, d, out + i + k);
  for (; i < n; ++i) out[i] = value;
}

// ClearWide's values for pixels [begin, end) of an 8-bit frame, streamed (StreamFill).
void ClearStreamWide(Image& frame, std::size_t begin, std::size_t end) {
  if (frame.format != ColourFormat::Unorm8) return ClearWide(frame, begin, end);
  StreamFill(DI(), 0, reinterpret_cast<std::int32_t*>(frame.rgba8.data()) + begin, end - begin);
  StreamFill(D(), 1.0f, frame.depth.data() + begin, end - begin);
}

// Lights what the staging holds: the held vectors first, then the staged pixels (ShadeStaging).
void ShadeFlushWide(Staging& st, Image& frame) {
  if (st.ctx.orthographic) {
    LightHeld<true>(st, frame);
    if (st.count > 0) LightStagedPixels<true>(st, st.ctx, frame, st.count);
  } else {
    LightHeld<false>(st, frame);
    if (st.count > 0) LightStagedPixels<false>(st, st.ctx, frame, st.count);
  }
  st.count = 0;
  st.triangle = nullptr;
  st.from_triangle = 0;
}

// The flush at the end of a band (shade_flush_wide): the staged pixels, and the band's
// non-temporal stores (ClearStreamWide) ordered before what follows, once a band rather than at
// every flush within it.
void FlushBandWide(Staging& st, Image& frame) {
  if (st.adaptive.shade_queue) st.adaptive.shade_queue(st, frame);  // adaptive:TOL's queued spans
  ShadeFlushWide(st, frame);
  hwy::FlushStream();
}

// Appends the lanes of v that `pass` (mask_bits: its bits) selects to `out`, which has room for a
// vector. AVX-512 compresses natively; on AVX2, Highway 1.0.3's CompressStore builds its 1 KiB
// index table on the stack at every call (a local constexpr array), which was 36 % of the raster
// stage's instructions on 'spheres' (callgrind, 640x480), so the lanes are permuted by a table of
// our own, built once at compile time (one permutation a vector; copied lane by lane before:
// callgrind, a 1080p frame, spheres 117.5 M -> 110.2 M instructions, Suzanne 41.8 M -> 39.4 M).
// Other targets copy the lanes one by one.
#if HWY_TARGET == HWY_AVX2
// For each mask of 8 lanes, the indices of its lanes in order, 3 bits each: Append's permutation.
constexpr std::array<std::uint32_t, 256> CompressedLanes() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t mask = 0; mask < 256; ++mask)
    for (std::uint32_t lane = 0, at = 0; lane < 8; ++lane)
      if (mask & (1u << lane)) table[mask] |= lane << (3 * at++);
  return table;
}
constexpr std::array<std::uint32_t, 256> kCompressedLanes = CompressedLanes();
#endif

template <class DV, class VV, class MV, class T>
HWY_INLINE void Append(DV d, VV v, MV pass, std::uint64_t mask_bits, T* out) {
#if HWY_TARGET <= HWY_AVX3
  (void)mask_bits;
  hn::CompressStore(v, pass, d, out);
#elif HWY_TARGET == HWY_AVX2
  (void)pass;
  const hn::RebindToSigned<DV> di;
  const auto shifts = hn::Mul(hn::Iota(di, 0), hn::Set(di, 3));
  const auto lanes = hn::And(hn::Shr(hn::Set(di, std::int32_t(kCompressedLanes[mask_bits])), shifts), hn::Set(di, 7));
  hn::StoreU(hn::TableLookupLanes(v, hn::IndicesFromVec(d, lanes)), d, out);
#else
  (void)pass;
  HWY_ALIGN T lanes[kMaxLanes];
  hn::Store(v, d, lanes);
  for (; mask_bits != 0; mask_bits &= mask_bits - 1) *out++ = lanes[__builtin_ctzll(mask_bits)];
#endif
}

// The screen parameter t_v of the lanes from pixel i (span_tv, SpanPixels::tv), and eq. 4 at it
// (exact_tw, models/polynomial.h), each the scalar code's operations in its order.
HWY_INLINE V LaneTv(V offset0, V inv_length, hn::Vec<DI> pixel) {  // each lane its own span's
  return hn::Mul(hn::Add(offset0, hn::ConvertTo(D(), pixel)), inv_length);
}
HWY_INLINE V LaneTv(float offset0, float inv_length, hn::Vec<DI> pixel) {
  return LaneTv(hn::Set(D(), offset0), hn::Set(D(), inv_length), pixel);
}
HWY_INLINE V LaneTv(float offset0, float inv_length, int i) {
  return LaneTv(offset0, inv_length, hn::Add(hn::Iota(DI(), 0), hn::Set(DI(), i)));
}
HWY_INLINE V ExactTw(V t, V oow_a, V oow_b) {
  const D d;
  const V q = hn::Mul(t, oow_b);
  return hn::Div(q, hn::Add(hn::Mul(hn::Sub(hn::Set(d, 1.0f), t), oow_a), q));
}
HWY_INLINE V ExactTw(V t, float oow_a, float oow_b) { return ExactTw(t, hn::Set(D(), oow_a), hn::Set(D(), oow_b)); }

// span_polynomial_tw (models/polynomial.h) of the lanes from pixel i: each half of the vector's
// lanes in doubles, every step the scalar step; lanes beyond the span's ends take eq. 4, as the
// scalar code does (tested only on spans that reach beyond an end, and a division only for a
// vector that holds such a lane of the span's, `inside`).
HWY_INLINE V PolynomialTw(const SpanPolynomial& p, int i, M inside) {
  const D d;
#if HWY_TARGET == HWY_SCALAR  // built as Highway's baseline, never dispatched to (compiled_targets)
  (void)inside;
  return hn::Set(d, span_polynomial_tw(p, i));
#else
  const DI di;
  const hn::Half<D> dh;
  const hn::Half<DI> dih;
  const hn::Rebind<double, hn::Half<D>> dd;
  const auto index = hn::Add(hn::Iota(di, 0), hn::Set(di, i));
  const auto zero = hn::Zero(dd), one = hn::Set(dd, 1.0);
  auto half = [&](hn::Vec<hn::Half<DI>> lane_index) {
    const auto pixel = hn::PromoteTo(dd, lane_index);
    const auto first = hn::Lt(pixel, hn::Set(dd, double(p.split)));  // piece 0's lanes
    auto t = hn::Add(hn::Set(dd, p.t0), hn::Mul(pixel, hn::Set(dd, p.dt)));
    if (p.reflect) t = hn::Sub(one, t);
    auto coefficient = [&](int k) { return hn::IfThenElse(first, hn::Set(dd, p.c[0][k]), hn::Set(dd, p.c[1][k])); };
    auto v = coefficient(p.degree);
    for (int k = p.degree - 1; k >= 0; --k) v = hn::Add(hn::Mul(v, t), coefficient(k));
    if (p.reflect) v = hn::Sub(one, v);
    v = hn::IfThenElse(hn::Lt(v, zero), zero, hn::IfThenElse(hn::Gt(v, one), one, v));
    return hn::DemoteTo(dh, v);
  };
  const V tw = hn::Combine(d, half(hn::UpperHalf(dih, index)), half(hn::LowerHalf(dih, index)));
  if (p.within_ends) return tw;
  const V t = LaneTv(p.offset0, p.inv_length, i);
  const M within = hn::And(hn::Ge(t, hn::Zero(d)), hn::Le(t, hn::Set(d, 1.0f)));  // !beyond_span_ends
  if (hn::AllFalse(d, hn::AndNot(within, inside))) return tw;
  return hn::IfThenElse(within, tw, ExactTw(t, p.oow_a, p.oow_b));
#endif
}

// span_tw of shade.h for the lanes from pixel i of the span: the array's, or the formula's.
template <InlineTw kTw>
HWY_INLINE V SpanTw(const SpanPixels<float>& span, const SpanEnd& a, const SpanEnd& b, const float* tw, int i, M inside) {
  const D d;
  if constexpr (kTw == InlineTw::None) return hn::MaskedLoad(inside, d, tw + i);
  if constexpr (kTw == InlineTw::Polynomial) return span.poly ? PolynomialTw(*span.poly, i, inside) : hn::MaskedLoad(inside, d, tw + i);
  const V t = LaneTv(span.offset0, span.inv_length, i);
  if constexpr (kTw == InlineTw::Linear) return t;
  return ExactTw(t, a.oow, b.oow);
}

bool LitAlike(const ShadeContext& a, const ShadeContext& b) {
  return a.material == b.material && a.lights == b.lights && a.orthographic == b.orthographic &&
         a.flip_normal == b.flip_normal && a.lit_vertices == b.lit_vertices;
}

// A span of a pixel or two with the varyings from t_w (most spans of 'tiny' and of
// MetalRoughSpheresNoTextures): the scalar code's depth and t_w (PlaneT::at, span_tw of shade.h),
// which the vector path equals on each lane, and its lerp step for step, and the pixels staged in
// lane order as that path stages them (a vector of at least twice as many lanes always stages
// them). Without a vector's fixed costs (masks, lane indices, broadcasts) per such span, 'tiny' at
// 1080p runs 5 % fewer instructions a frame with spans of one pixel so (callgrind, AVX2).
constexpr int kFewPixels = 2;

template <InlineTw kTw, bool kRecords, bool kOrtho>
HWY_INLINE void ShadeFewPixels(const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                               const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb,
                               Image& frame, Staging& st, int lanes) {
  for (int i = 0; i < span.count; ++i) {
    const int x = x0 + i;
    const std::size_t at = frame.index(x, y);
    const float z = std::clamp(t.z.at(x, y), 0.0f, 1.0f);  // shade_pixels' depth
    if (!(z < frame.depth[at])) continue;
    float w;  // span_tw of shade.h, its branch on the draw's InlineTw taken at compile time
    if constexpr (kTw == InlineTw::None) w = tw[i];
    else if constexpr (kTw == InlineTw::Polynomial) w = span.poly ? span_polynomial_tw(*span.poly, i) : tw[i];
    else if constexpr (kTw == InlineTw::Linear) w = span.tv(i);
    else w = exact_tw(span.tv(i), a.oow, b.oow);
    frame.depth[at] = z;
    if constexpr (kRecords) {
      if (!frame.error_bound_lsb.empty()) frame.error_bound_lsb[at] = bound_lsb;
      if (!frame.texture_bound_lsb.empty()) frame.texture_bound_lsb[at] = 0.0f;  // no material inputs here
      if (!frame.primitive.empty()) frame.primitive[at] = {t.primitive, std::uint32_t(t.instance)};
    }
    if (st.triangle != &t) {
      st.triangle = &t;
      st.from_triangle = 0;
    }
    for (int k = 0; k < 3; ++k) {
      st.v[k][st.count] = a.normal[k] + w * (b.normal[k] - a.normal[k]);
      st.v[3 + k][st.count] = a.position[k] + w * (b.position[k] - a.position[k]);
    }
    st.pixel[st.count] = std::int32_t(at);
    ++st.count;
    ++st.from_triangle;
    if (st.count >= kLitTogether * lanes) {  // full vectors: lit; nothing is left over (one pixel was added)
      LightFullStaging<kOrtho>(st, frame);
      st.count = 0;
      st.from_triangle = 0;
    }
  }
}

// A vector of a span's pixels from pixel i, and the depth test LESS on it (shade_pixels'):
// masked loads and stores touch only the span's own pixels (no read or write past its end).
struct PixelVector {
  M inside;             // the lanes within the span
  std::size_t at;       // the frame index of lane 0
  hn::Vec<DI> lane_x;   // each lane's x
  V x, z;               // x as float; depth, clamped to [0, 1]
  M pass;               // the lanes that pass the depth test
};

HWY_INLINE PixelVector TestDepth(const SetupTriangle& t, const Image& frame, std::size_t row, int x0, int i, int count,
                                 V y) {
  const D d;
  const DI di;
  PixelVector p;
  p.inside = hn::FirstN(d, std::size_t(std::min(int(hn::Lanes(d)), count - i)));
  p.at = row + std::size_t(x0 + i);
  p.lane_x = hn::Add(hn::Iota(di, 0), hn::Set(di, x0 + i));
  p.x = hn::ConvertTo(d, p.lane_x);
  p.z = StdClamp(PlaneAt(t.z, p.x, y), hn::Zero(d), hn::Set(d, 1.0f));
  p.pass = hn::And(p.inside, hn::Lt(p.z, hn::MaskedLoad(p.inside, d, &frame.depth[p.at])));
  return p;
}

// The passing lanes' depth, and, where the frame records them, their error bound and triangle id
// (each passing lane, lowest first): what does not wait for the colour.
template <bool kRecords>
HWY_INLINE void WriteDepthAndRecords(const SetupTriangle& t, const PixelVector& p, float bound_lsb, Image& frame) {
  hn::BlendedStore(p.z, p.pass, D(), &frame.depth[p.at]);
  if constexpr (kRecords) {
    const bool bounds = !frame.error_bound_lsb.empty(), ids = !frame.primitive.empty();
    if (!bounds && !ids) return;
    for (std::uint64_t bits = MaskBits(p.pass); bits != 0; bits &= bits - 1) {
      const std::size_t at = p.at + std::size_t(__builtin_ctzll(bits));
      if (bounds) frame.error_bound_lsb[at] = bound_lsb;
      if (bounds && !frame.texture_bound_lsb.empty()) frame.texture_bound_lsb[at] = 0.0f;  // no material inputs here
      if (ids) frame.primitive[at] = {t.primitive, std::uint32_t(t.instance)};
    }
  }
}

// Writes colour c to the passing lanes of p, as the scalar code converts it (to_rgba8, or float
// with alpha 1).
HWY_INLINE void WriteColour(const V3& c, const PixelVector& p, Image& frame) {
  const D d;
  const DI di;
  if (frame.format == ColourFormat::Unorm8) {
    hn::BlendedStore(PackRgba8(c), hn::RebindMask(di, p.pass), di, reinterpret_cast<std::int32_t*>(&frame.rgba8[p.at]));
    return;
  }
  HWY_ALIGN float r[kMaxLanes], g[kMaxLanes], b[kMaxLanes];
  hn::Store(c.x, d, r);
  hn::Store(c.y, d, g);
  hn::Store(c.z, d, b);
  for (std::uint64_t bits = MaskBits(p.pass); bits != 0; bits &= bits - 1) {
    const int lane = __builtin_ctzll(bits);
    frame.rgba[p.at + std::size_t(lane)] = glm::vec4(r[lane], g[lane], b[lane], 1.0f);
  }
}

// Stages the lanes of a vector that `pass` selects, their varyings (normal xyz, position xyz) and
// frame indices, after the staging's (the current triangle's, ShadeStaging); once kLitTogether
// vectors are full they are lit and the rest (fewer than a vector) kept.
template <bool kOrtho>
HWY_INLINE void StagePassing(Staging& st, Image& frame, const V (&vary)[6], hn::Vec<DI> pixel, M pass) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const std::uint64_t pass_mask = MaskBits(pass);  // only the staged lanes need them as bits
  for (int k = 0; k < 6; ++k) Append(d, vary[k], pass, pass_mask, st.v[k] + st.count);
  Append(di, pixel, hn::RebindMask(di, pass), pass_mask, st.pixel + st.count);
  const int added = __builtin_popcountll(pass_mask);
  st.count += added;
  st.from_triangle += added;
  if (st.count >= kLitTogether * lanes) {  // full vectors: light them, keep the rest (fewer than a vector)
    LightFullStaging<kOrtho>(st, frame);
    st.count -= kLitTogether * lanes;
    st.from_triangle = std::min(st.from_triangle, st.count);
    // The rest moved down a whole vector at a time (lanes past count are never read): a call to
    // memmove per array cost more than the lighting's share of the pixels (callgrind, 'spheres').
    const std::size_t lit = std::size_t(kLitTogether * lanes);
    for (int k = 0; k < 6; ++k) hn::Store(hn::Load(d, st.v[k] + lit), d, st.v[k]);
    hn::Store(hn::Load(di, st.pixel + lit), di, st.pixel);
  }
}

// The span a vector of pixels at a time (ShadeSpanWide). Not inlined into it: a span of a pixel
// or two, which does not come here, no longer pays for this loop's registers and stack on entry
// (MetalRoughSpheresNoTextures at 1080p: 1.8 % fewer instructions a frame, 'tiny' 0.5 %; callgrind).
template <VaryingPlanes kVaryings, InlineTw kTw, bool kRecords, bool kOrtho>
HWY_NOINLINE void ShadeVectors(const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                               const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb,
                               Image& frame, Staging& st) {
  static_assert(sizeof(Rgba8) == sizeof(std::int32_t));
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const std::size_t row = frame.index(0, y);
  const glm::vec3 dn = b.normal - a.normal, dp = b.position - a.position;
  const V yv = hn::Set(d, float(y)), zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  for (int i = 0; i < span.count; i += lanes) {
    const PixelVector px = TestDepth(t, frame, row, x0, i, span.count, yv);
    const M inside = px.inside, pass = px.pass;
    const V xv = px.x;
    if (hn::AllFalse(d, pass)) continue;
    V3 nrm{zero, zero, zero}, pos{zero, zero, zero};
    switch (kVaryings) {
      case VaryingPlanes::None: {
        const V w = SpanTw<kTw>(span, a, b, tw, i, inside);
        auto lerp = [&](float from, float delta) { return hn::Add(hn::Set(d, from), hn::Mul(w, hn::Set(d, delta))); };
        nrm = {lerp(a.normal.x, dn.x), lerp(a.normal.y, dn.y), lerp(a.normal.z, dn.z)};
        pos = {lerp(a.position.x, dp.x), lerp(a.position.y, dp.y), lerp(a.position.z, dp.z)};
        break;
      }
      case VaryingPlanes::Perspective: {
        const V w = hn::Div(one, PlaneAt(t.oow, xv, yv));
        nrm = {hn::Mul(PlaneAt(t.varying[0], xv, yv), w), hn::Mul(PlaneAt(t.varying[1], xv, yv), w),
               hn::Mul(PlaneAt(t.varying[2], xv, yv), w)};
        pos = {hn::Mul(PlaneAt(t.varying[3], xv, yv), w), hn::Mul(PlaneAt(t.varying[4], xv, yv), w),
               hn::Mul(PlaneAt(t.varying[5], xv, yv), w)};
        break;
      }
      case VaryingPlanes::Linear:
        nrm = {PlaneAt(t.varying[0], xv, yv), PlaneAt(t.varying[1], xv, yv), PlaneAt(t.varying[2], xv, yv)};
        pos = {PlaneAt(t.varying[3], xv, yv), PlaneAt(t.varying[4], xv, yv), PlaneAt(t.varying[5], xv, yv)};
        break;
    }
    // What does not depend on lighting is written now; the colour when the pixel is lit.
    WriteDepthAndRecords<kRecords>(t, px, bound_lsb, frame);
    // A vector more than three quarters full is lit where it stands; fewer pixels wait for
    // others (more than half, before staging took a permutation on AVX2: BM_Frame one thread,
    // spheres 13.6 -> 13.0 ms, tiny 17.4 -> 17.0, Suzanne 3.85 -> 3.76, corridor the same; all
    // but full vectors staged was no better).
    // Such vectors are held, across spans and triangles lit alike, until kLitTogether of them are
    // lit together, in the order they were held; earlier triangles' staged pixels are lit first,
    // so the staging then holds only this triangle's pixels, and a triangle's pixels are
    // distinct, so their order against this vector's is free (ShadeStaging).
    if (4 * int(hn::CountTrue(d, pass)) > 3 * lanes) {
      const bool earlier = st.count > (st.triangle == &t ? st.from_triangle : 0);
      if (earlier) ShadeFlushWide(st, frame);  // earlier triangles' colours first
      Hold(st, nrm, pos, pass, px.at);
      if (st.holding == kLitTogether) LightHeld<kOrtho>(st, frame);
      continue;
    }
    if (st.triangle != &t) {
      st.triangle = &t;
      st.from_triangle = 0;
    }
    const V vary[6] = {nrm.x, nrm.y, nrm.z, pos.x, pos.y, pos.z};
    StagePassing<kOrtho>(st, frame, vary, hn::Add(px.lane_x, hn::Set(di, std::int32_t(row))), pass);
  }
}

// rate:N's kernels, a part of this file kept apart.
#include "cpu/shade_wide_coarse-inl.h"  // NOLINT(build/include)

// adaptive:TOL's kernels, a part of this file kept apart.
#include "cpu/shade_wide_adaptive-inl.h"  // NOLINT(build/include)

// The texture reads' float path, kept beside texture_sample.cpp, and a textured span's deferred
// pixels' varyings and coefficients, beside shade_inputs.cpp.
#include "cpu/texture_sample_wide-inl.h"  // NOLINT(build/include)
#include "cpu/shade_inputs_wide-inl.h"  // NOLINT(build/include)
#include "cpu/vertex_lighting_wide-inl.h"  // NOLINT(build/include)

// gouraud's span (WideDraw::lit_vertices): the colour planes evaluated as the Perspective case of
// ShadeVectors evaluates the varyings' (the front face's colour in varyings 0-2, the back's in
// 3-5) and written at once: there is nothing to light, so nothing is staged.
template <bool kRecords>
void ShadeVertexLit(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd&, const SpanEnd&,
                    const SpanPixels<float>& span, const float*, int x0, int y, float bound_lsb, Image& frame) {
  const D d;
  const PlaneT<float>* colour = t.varying + (ctx.flip_normal ? 3 : 0);
  const std::size_t row = frame.index(0, y);
  const V yv = hn::Set(d, float(y)), one = hn::Set(d, 1.0f);
  for (int i = 0; i < span.count; i += int(hn::Lanes(d))) {
    const PixelVector px = TestDepth(t, frame, row, x0, i, span.count, yv);
    if (hn::AllFalse(d, px.pass)) continue;
    const V w = hn::Div(one, PlaneAt(t.oow, px.x, yv));
    const V3 c{hn::Mul(PlaneAt(colour[0], px.x, yv), w), hn::Mul(PlaneAt(colour[1], px.x, yv), w),
               hn::Mul(PlaneAt(colour[2], px.x, yv), w)};
    WriteDepthAndRecords<kRecords>(t, px, bound_lsb, frame);
    WriteColour(c, px, frame);
  }
}

// The kernel for one kind of draw (shade_wide.h, WideDraw): where the varyings come from, which
// t_w the kernel computes itself, whether bounds or ids are recorded, orthographic or perspective;
// no branch on them per vector.
template <VaryingPlanes kVaryings, InlineTw kTw, bool kRecords, bool kOrtho>
void ShadeSpanWide(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                   const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb, Image& frame) {
  Staging& st = *ctx.staging;
  if (st.triangle != &t) {  // the staged pixels' lighting is this triangle's when it staged them last
    if ((st.count > 0 || st.holding > 0) && !LitAlike(st.ctx, ctx)) ShadeFlushWide(st, frame);
    st.ctx = ctx;
  }
  if constexpr (kVaryings == VaryingPlanes::None) {  // staged as the loop would stage them
    const int lanes = int(hn::Lanes(D()));
    if (span.count <= kFewPixels && 2 * kFewPixels <= lanes)
      return ShadeFewPixels<kTw, kRecords, kOrtho>(t, a, b, span, tw, x0, y, bound_lsb, frame, st, lanes);
  }
  ShadeVectors<kVaryings, kTw, kRecords, kOrtho>(t, a, b, span, tw, x0, y, bound_lsb, frame, st);
}

// A small triangle's rows together, a part of this file kept apart.
#include "cpu/shade_wide_rows-inl.h"  // NOLINT(build/include)

// rate:N's kernel: a span shorter than kCoarseFrom is lit at every pixel, as ShadeSpanWide lights
// it; a longer one is shaded coarsely, after earlier triangles' staged pixels are written.
template <InlineTw kTw, bool kRecords, bool kOrtho>
void ShadeSpanCoarse(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                     const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb, Image& frame) {
  if (span.count < kCoarseFrom) return ShadeSpanWide<VaryingPlanes::None, kTw, kRecords, kOrtho>(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
  ShadeCoarse<kTw, kRecords>(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame, BeforeCoarseSpan(ctx, t, frame).coarse);
}

// adaptive:TOL's kernel: a span shorter than kCoarseFrom is lit at every pixel, as ShadeSpanWide
// lights it; a longer one is queued with the triangle's other long spans (ShadeQueue), and the
// queue is shaded before a span of another triangle, when it is full, and at the end of the band
// (FlushBandWide). Its t_w is copied into the queue, or computed there by eq. 4 a vector at a time
// as span_tw computes it.
constexpr std::size_t kQueuedSpans = 64;

template <InlineTw kTw, bool kRecords, bool kOrtho>
void ShadeSpanAdaptive(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                       const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb, Image& frame) {
  Staging& st = *ctx.staging;
  AdaptivePoints& ap = st.adaptive;
  if (ap.shade_queue && ap.queued_triangle != &t) ap.shade_queue(st, frame);
  if (span.count < kCoarseFrom) return ShadeSpanWide<VaryingPlanes::None, kTw, kRecords, kOrtho>(ctx, t, a, b, span, tw, x0, y, bound_lsb, frame);
  if (!ap.shade_queue) {
    ap.queued_triangle = &t;
    ap.queued_ctx = ctx;
    ap.shade_queue = &ShadeQueue<kRecords, kOrtho>;
  }
  const D d;
  const int lanes = int(hn::Lanes(d)), at = ap.queued_tw_count;
  // Grown, never shrunk: a resize would zero what the span writes next.
  if (ap.queued_tw.size() < std::size_t(at + span.count + lanes)) ap.queued_tw.resize(std::size_t(2 * (at + span.count + lanes)));
  if constexpr (kTw == InlineTw::Exact) {
    for (int i = 0; i < span.count; i += lanes)
      hn::StoreU(ExactTw(LaneTv(span.offset0, span.inv_length, i), a.oow, b.oow), d, &ap.queued_tw[std::size_t(at + i)]);
  } else {
    std::copy(tw, tw + span.count, ap.queued_tw.begin() + at);
  }
  ap.queued_tw_count = at + span.count;
  ap.queue.push_back(QueuedSpan{a, b, SpanPixels<float>{span.offset0, span.inv_length, span.count, nullptr}, x0, y, bound_lsb, at, 0});
  if (ap.queue.size() >= kQueuedSpans) ap.shade_queue(st, frame);
}

template <InlineTw kTw>
WideShadeKernel AdaptiveKernelFor(const WideDraw& draw) {
  if (draw.records)
    return draw.orthographic ? &ShadeSpanAdaptive<kTw, true, true> : &ShadeSpanAdaptive<kTw, true, false>;
  return draw.orthographic ? &ShadeSpanAdaptive<kTw, false, true> : &ShadeSpanAdaptive<kTw, false, false>;
}

template <InlineTw kTw>
WideShadeKernel CoarseKernelFor(const WideDraw& draw) {
  if (draw.records)
    return draw.orthographic ? &ShadeSpanCoarse<kTw, true, true> : &ShadeSpanCoarse<kTw, true, false>;
  return draw.orthographic ? &ShadeSpanCoarse<kTw, false, true> : &ShadeSpanCoarse<kTw, false, false>;
}

// The instantiation of ShadeSpanWide for a kind of draw.
template <VaryingPlanes kVaryings, InlineTw kTw>
WideShadeKernel KernelFor(const WideDraw& draw) {
  if (draw.records)
    return draw.orthographic ? &ShadeSpanWide<kVaryings, kTw, true, true> : &ShadeSpanWide<kVaryings, kTw, true, false>;
  return draw.orthographic ? &ShadeSpanWide<kVaryings, kTw, false, true> : &ShadeSpanWide<kVaryings, kTw, false, false>;
}

WideShadeKernel SelectKernel(const WideDraw& draw) {
  if (draw.lit_vertices) return draw.records ? &ShadeVertexLit<true> : &ShadeVertexLit<false>;
  if (draw.adaptive_shading && draw.varyings == VaryingPlanes::None)  // adaptive:TOL: short spans' t_w inline, or bounds
    return draw.inline_tw == InlineTw::Exact ? AdaptiveKernelFor<InlineTw::Exact>(draw) : AdaptiveKernelFor<InlineTw::None>(draw);
  if (draw.rate > 1 && draw.varyings == VaryingPlanes::None)  // t_w exact: inline, or the array with bounds
    return draw.inline_tw == InlineTw::Exact ? CoarseKernelFor<InlineTw::Exact>(draw) : CoarseKernelFor<InlineTw::None>(draw);
  switch (draw.varyings) {
    case VaryingPlanes::Perspective: return KernelFor<VaryingPlanes::Perspective, InlineTw::None>(draw);
    case VaryingPlanes::Linear: return KernelFor<VaryingPlanes::Linear, InlineTw::None>(draw);
    case VaryingPlanes::None: break;
  }
  switch (draw.inline_tw) {
    case InlineTw::Exact: return KernelFor<VaryingPlanes::None, InlineTw::Exact>(draw);
    case InlineTw::Linear: return KernelFor<VaryingPlanes::None, InlineTw::Linear>(draw);
    case InlineTw::Polynomial: return KernelFor<VaryingPlanes::None, InlineTw::Polynomial>(draw);
    case InlineTw::None: break;
  }
  return KernelFor<VaryingPlanes::None, InlineTw::None>(draw);
}

}  // namespace HWY_NAMESPACE
}  // namespace pcphong
HWY_AFTER_NAMESPACE();
#endif  // HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3

#if HWY_ONCE
namespace pcphong {
namespace {

using FlushKernel = void (*)(ShadeStaging&, Image&);
using MaterialLighting = void (*)(const ShadeContext&, MaterialPixels&);
using KernelSelector = WideShadeKernel (*)(const WideDraw&);
using RowsKernelSelector = WideRowsKernel (*)(const WideDraw&);

struct Target {
  const char* name;
  std::int64_t bit;
  KernelSelector select;
  RowsKernelSelector select_rows;
  int (*lanes)();  // floats a vector
  FlushKernel flush;
  WideClear clear;
  WideClear clear_stream;
  MaterialLighting light_material;
  WideTextureReads sample_run;
  WideQuadLods quad_lods;
  WideMaterialDepthTest material_depth_test;
  WideMaterialRows material_rows;
  WideMaterialRowEnds material_row_ends;
  WideMaterialVaryings material_varyings;
  WideMaterialPlaneVaryings material_plane_varyings;
  WideMaterialCoefficients material_coefficients;
  WideCoarseLightSums coarse_light_sums;
  WideCoarseSpanSums coarse_span_sums;
  WideCoarseColours coarse_colours;
  WideVertexLighting vertex_lighting;
};

// Only targets with fused multiply-adds: the planes and the pow polynomials need them exact.
const std::vector<Target>& compiled_targets() {
  static const std::vector<Target> t = {
#if HWY_TARGETS & HWY_AVX3
      {"avx3", HWY_AVX3, &N_AVX3::SelectKernel, &N_AVX3::SelectRowsKernel, &N_AVX3::FloatLanes, &N_AVX3::FlushBandWide, &N_AVX3::ClearWide, &N_AVX3::ClearStreamWide,
       &N_AVX3::LightMaterialPixels, &N_AVX3::SampleRun, &N_AVX3::QuadLodsRow,
       &N_AVX3::MaterialDepthTest, &N_AVX3::MaterialRowsStage, &N_AVX3::MaterialRowEnds, &N_AVX3::MaterialVaryings, &N_AVX3::MaterialPlaneVaryings, &N_AVX3::MaterialCoefficients, &N_AVX3::CoarseLightSums,
       &N_AVX3::CoarseSpanSums, &N_AVX3::CoarseMaterialColours, &N_AVX3::LightVertexBlock},
#endif
#if HWY_TARGETS & HWY_AVX2
      {"avx2", HWY_AVX2, &N_AVX2::SelectKernel, &N_AVX2::SelectRowsKernel, &N_AVX2::FloatLanes, &N_AVX2::FlushBandWide, &N_AVX2::ClearWide, &N_AVX2::ClearStreamWide,
       &N_AVX2::LightMaterialPixels, &N_AVX2::SampleRun, &N_AVX2::QuadLodsRow,
       &N_AVX2::MaterialDepthTest, &N_AVX2::MaterialRowsStage, &N_AVX2::MaterialRowEnds, &N_AVX2::MaterialVaryings, &N_AVX2::MaterialPlaneVaryings, &N_AVX2::MaterialCoefficients, &N_AVX2::CoarseLightSums,
       &N_AVX2::CoarseSpanSums, &N_AVX2::CoarseMaterialColours, &N_AVX2::LightVertexBlock},
#endif
  };
  return t;
}

// The best available target that `name` allows ("auto": any), or null.
const Target* find_target(const std::string& name) {
  for (const Target& t : compiled_targets())
    if ((hwy::SupportedTargets() & t.bit) && (name == "auto" || name == t.name)) return &t;
  return nullptr;
}

const Target*& chosen() {  // null: the scalar code
  static const Target* k = [] {
    const char* env = std::getenv("PCPHONG_SIMD");
    return find_target(env && *env ? env : "auto");
  }();
  return k;
}

}  // namespace

std::vector<std::string> available_simd_targets() {
  std::vector<std::string> out;
  for (const Target& t : compiled_targets())
    if (hwy::SupportedTargets() & t.bit) out.push_back(t.name);
  return out;
}

void set_simd_target(const std::string& name) {
  if (name == "scalar") {
    chosen() = nullptr;
    return;
  }
  const Target* t = find_target(name);
  if (t || name == "auto") {
    chosen() = t;
    return;
  }
  throw std::invalid_argument("SIMD target '" + name + "' is not available here (scalar, auto" +
                              [] { std::string s; for (const auto& n : available_simd_targets()) s += ", " + n; return s; }() + ")");
}

std::string simd_target() { return chosen() ? chosen()->name : "scalar"; }

WideVertexLighting wide_vertex_lighting() { return chosen() ? chosen()->vertex_lighting : nullptr; }

void set_wide_kernels(ShadeStaging& staging, const WideDraw& draw) {
  const Target* t = chosen();
  staging.kernel = t ? t->select(draw) : nullptr;
  staging.rows_kernel = t ? t->select_rows(draw) : nullptr;
  staging.rows_lanes = t ? t->lanes() : 0;
  staging.rows_longest = draw.rate > 1 || draw.adaptive_shading ? kCoarseFrom - 1 : std::numeric_limits<int>::max();
  staging.flush = t ? t->flush : nullptr;
  staging.clear = t ? t->clear : nullptr;
  staging.clear_stream = t ? t->clear_stream : nullptr;
  staging.light_material = t ? t->light_material : nullptr;
  staging.sample_run = t ? t->sample_run : nullptr;
  staging.quad_lods = t ? t->quad_lods : nullptr;
  staging.material_depth_test = t ? t->material_depth_test : nullptr;
  staging.material_rows = t ? t->material_rows : nullptr;
  staging.material_row_ends = t ? t->material_row_ends : nullptr;
  staging.material_varyings = t ? t->material_varyings : nullptr;
  staging.material_plane_varyings = t ? t->material_plane_varyings : nullptr;
  staging.material_coefficients = t ? t->material_coefficients : nullptr;
  staging.coarse_light_sums = t ? t->coarse_light_sums : nullptr;
  staging.coarse_span_sums = t ? t->coarse_span_sums : nullptr;
  staging.coarse_colours = t ? t->coarse_colours : nullptr;
}

void shade_flush_wide(ShadeStaging& staging, Image& frame) {
  if (staging.flush) staging.flush(staging, frame);  // the target that staged the pixels
}

}  // namespace pcphong
#endif  // HWY_ONCE
