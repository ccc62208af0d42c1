// Every step below is one of llvmpipe's, in its order and rounding (MESA-TEXTURES.md sections
// 3-5, read in lp_bld_sample.c, lp_bld_sample_aos.c, lp_bld_sample_soa.c); a tie or an out-of-
// range conversion goes the way the x86 instruction llvmpipe emits takes it.
#include "cpu/texture_sample.h"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>

namespace pcphong {
namespace {

// fl(1 / 255): how llvmpipe turns an 8-bit value into a float (lp_build_unsigned_norm_to_float).
// Not always RN(c / 255): 126 of the 256 values differ (section 4, "Output").
const float kInv255 = std::bit_cast<float>(0x3B808081u);
// The largest float below 1 (the NPOT repeat's clamp of fract(s)).
const float kBelowOne = std::bit_cast<float>(0x3F7FFFFFu);

// The helpers are always inlined into the entry points below, so that each of those entry points
// builds (FMA or not) compiles them as its own.
// cvtps2dq: rounded to nearest even; NaN or out of range gives INT_MIN.
[[gnu::always_inline]] inline int round_to_int(float x) {
  if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT_MIN;
  return int(std::nearbyint(x));
}
// cvttps2dq: truncated; NaN or out of range gives INT_MIN.
[[gnu::always_inline]] inline int trunc_to_int(float x) {
  if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT_MIN;
  return int(x);
}
[[gnu::always_inline]] inline int floor_to_int(float x) { return trunc_to_int(std::floor(x)); }
// Integer subtraction as the vector instruction wraps it.
[[gnu::always_inline]] inline int wrapping_sub(int a, int b) { return int(std::uint32_t(a) - std::uint32_t(b)); }

[[gnu::always_inline]] inline bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// The size of `level` along an axis whose base size is `base` (section 4: max(1, base >> level)).
[[gnu::always_inline]] inline int level_size(int base, int level) { return std::max(1, base >> level); }

// One axis's texel pair and weight.
struct Tap {
  int i0 = 0, i1 = 0;
  int weight8 = 0;   // 8-bit path: 0..255
  float weight = 0;  // float path
};

// Section 4, "Nearest" (8-bit path).
[[gnu::always_inline]] inline int nearest_aos(float s, int w, bool pot, Wrap wrap) {
  if (wrap == Wrap::Repeat) {
    if (pot) return floor_to_int(s * float(w)) & (w - 1);
    return trunc_to_int(std::min(s - std::floor(s), kBelowOne) * float(w));
  }
  return std::clamp(floor_to_int(s * float(w)), 0, w - 1);
}

// Section 4, "Bilinear: 8-bit sub-texel weights".
[[gnu::always_inline]] inline Tap linear_aos(float s, int w, bool pot, Wrap wrap) {
  Tap tap;
  if (wrap == Wrap::Repeat && !pot) {
    const int ui = wrapping_sub(round_to_int(((s - std::floor(s)) * float(w)) * 256.0f), 128);
    tap.weight8 = ui & 255;
    int x0 = ui >> 8;
    if (x0 < 0) x0 = w - 1;
    x0 = std::min(x0, w - 1);
    tap.i0 = x0;
    tap.i1 = x0 != w - 1 ? x0 + 1 : 0;
    return tap;
  }
  const int ui = wrapping_sub(round_to_int(s * float(w << 8)), 128);
  const int xi = ui >> 8;  // arithmetic shift
  tap.weight8 = ui & 255;
  if (wrap == Wrap::Repeat) {
    tap.i0 = xi & (w - 1);
    tap.i1 = tap.i0 == w - 1 ? 0 : tap.i0 + 1;
  } else {
    tap.i0 = std::clamp(xi, 0, w - 1);
    tap.i1 = (0 <= xi && xi < w - 1) ? tap.i0 + 1 : tap.i0;
  }
  return tap;
}

// The mirrored coordinate of section 5: |2 (s/2 - nearbyint(s/2))|, NaN -> 0 (ties to even).
[[gnu::always_inline]] inline float mirror(float s) {
  const float m = 0.5f * s;
  const float r = std::fabs(2.0f * (m - std::nearbyint(m)));
  return std::isnan(r) ? 0.0f : r;
}

// Section 5, "Nearest wrap" (float path).
[[gnu::always_inline]] inline int nearest_soa(float s, int w, bool pot, Wrap wrap) {
  const float wf = float(w);
  switch (wrap) {
    case Wrap::Repeat:
      if (pot) return floor_to_int(s * wf) & (w - 1);
      return trunc_to_int(std::min(s - std::floor(s), kBelowOne) * wf);
    case Wrap::ClampToEdge: return std::clamp(trunc_to_int(s * wf), 0, w - 1);
    case Wrap::MirroredRepeat: return std::min(trunc_to_int(mirror(s) * wf), w - 1);
  }
  return 0;
}

// Section 5, "Linear wrap".
[[gnu::always_inline]] inline Tap linear_soa(float s, int w, bool pot, Wrap wrap) {
  const float wf = float(w);
  Tap tap;
  switch (wrap) {
    case Wrap::Repeat: {
      if (pot) {
        const float c = s * wf - 0.5f, f = std::floor(c);
        const int i = trunc_to_int(f);
        tap.i0 = i & (w - 1);
        tap.i1 = (i + 1) & (w - 1);
        tap.weight = c - f;
      } else {
        const float c = (s - std::floor(s)) * wf - 0.5f, f = std::floor(c);
        tap.weight = c - f;
        tap.i0 = c < 0.0f ? w - 1 : trunc_to_int(f);
        tap.i1 = tap.i0 != w - 1 ? tap.i0 + 1 : 0;
      }
      break;
    }
    case Wrap::ClampToEdge: {
      const float c = std::max(std::min(s * wf, wf) - 0.5f, 0.0f), f = std::floor(c);
      tap.i0 = trunc_to_int(f);
      tap.weight = c - f;
      tap.i1 = std::min(tap.i0 + 1, w - 1);
      break;
    }
    case Wrap::MirroredRepeat: {
      const float c = mirror(s) * wf - 0.5f, f = std::floor(c);
      const int i = trunc_to_int(f);
      tap.weight = c - f;
      tap.i0 = std::max(i, 0);
      tap.i1 = std::min(i + 1, w - 1);
      break;
    }
  }
  return tap;
}

using Texel8 = std::array<int, 4>;

// A texel of `level`. A NaN or huge coordinate can leave a wrap's index outside the level (its
// INT_MIN conversions, which llvmpipe's own fetch would take elsewhere: not modelled,
// MESA-TEXTURES.md section 8, item 7); the index is clamped so that nothing outside is read.
[[gnu::always_inline]] inline Texel8 fetch8(const TextureLevelView& level, int x, int y) {
  x = std::clamp(x, 0, level.width - 1);
  y = std::clamp(y, 0, level.height - 1);
  const std::uint8_t* p = &level.rgba[(std::size_t(y) * std::size_t(level.width) + std::size_t(x)) * 4];
  return {p[0], p[1], p[2], p[3]};
}

// lerp8(w, a, b) = a + ((w (b - a) + 128) >> 8), arithmetic shift (section 4, "Lerp").
[[gnu::always_inline]] inline Texel8 lerp8(int w, const Texel8& a, const Texel8& b) {
  Texel8 c;
  for (int k = 0; k < 4; ++k) c[k] = a[k] + ((w * (b[k] - a[k]) + 128) >> 8);
  return c;
}

struct Axes {
  int base_w, base_h;
  bool pot_w, pot_h;
};

[[gnu::always_inline]] inline Texel8 filter_aos(const TextureView& image, const Axes& ax, const Sampler& smp, Filter filter, int level, float s, float t) {
  const TextureLevelView& l = image.levels[std::size_t(level)];
  const int w = level_size(ax.base_w, level), h = level_size(ax.base_h, level);
  if (filter == Filter::Nearest)
    return fetch8(l, nearest_aos(s, w, ax.pot_w, smp.wrap_s), nearest_aos(t, h, ax.pot_h, smp.wrap_t));
  const Tap x = linear_aos(s, w, ax.pot_w, smp.wrap_s), y = linear_aos(t, h, ax.pot_h, smp.wrap_t);
  const Texel8 r0 = lerp8(x.weight8, fetch8(l, x.i0, y.i0), fetch8(l, x.i1, y.i0));
  const Texel8 r1 = lerp8(x.weight8, fetch8(l, x.i0, y.i1), fetch8(l, x.i1, y.i1));
  return lerp8(y.weight8, r0, r1);
}

[[gnu::always_inline]] inline glm::vec4 decode(const TextureLevelView& level, int x, int y, bool srgb) {
  const Texel8 v = fetch8(level, x, y);
  const float* lut = srgb_decode_table();
  glm::vec4 c;
  for (int k = 0; k < 4; ++k) c[k] = srgb && k < 3 ? lut[v[k]] : float(v[k]) * kInv255;
  return c;
}

// fma(w, b - a, a) per channel (llvm.fmuladd, fused on this CPU: section 5, "Filtering").
[[gnu::always_inline]] inline glm::vec4 lerpf(float w, const glm::vec4& a, const glm::vec4& b) {
  glm::vec4 c;
  for (int k = 0; k < 4; ++k) c[k] = std::fma(w, b[k] - a[k], a[k]);
  return c;
}

// The float path's filter at one level. `emulate_nearest`: the linear path run for a pixel that
// wants nearest, its weights forced to (w > 0.5 ? 1 : 0) (section 3, "SoA").
[[gnu::always_inline]] inline glm::vec4 filter_soa(const TextureView& image, const Axes& ax, const Sampler& smp, bool srgb, Filter filter,
                     bool emulate_nearest, int level, float s, float t) {
  const TextureLevelView& l = image.levels[std::size_t(level)];
  const int w = level_size(ax.base_w, level), h = level_size(ax.base_h, level);
  if (filter == Filter::Nearest)
    return decode(l, nearest_soa(s, w, ax.pot_w, smp.wrap_s), nearest_soa(t, h, ax.pot_h, smp.wrap_t), srgb);
  Tap x = linear_soa(s, w, ax.pot_w, smp.wrap_s), y = linear_soa(t, h, ax.pot_h, smp.wrap_t);
  if (emulate_nearest) {
    x.weight = x.weight > 0.5f ? 1.0f : 0.0f;
    y.weight = y.weight > 0.5f ? 1.0f : 0.0f;
  }
  const glm::vec4 r0 = lerpf(x.weight, decode(l, x.i0, y.i0, srgb), decode(l, x.i1, y.i0, srgb));
  const glm::vec4 r1 = lerpf(x.weight, decode(l, x.i0, y.i1, srgb), decode(l, x.i1, y.i1, srgb));
  return lerpf(y.weight, r0, r1);
}

[[gnu::always_inline]] inline MipFilter effective_mip(const TextureView& image, const Sampler& smp) {
  return image.levels.size() <= 1 ? MipFilter::None : smp.mip;  // one level: NONE (section 3)
}

// The levels a minified quad reads under mip filter `mip` (NONE: the base level).
[[gnu::always_inline]] inline QuadLod minified_levels(const QuadLod& lod, MipFilter mip) {
  QuadLod l = lod;
  if (mip == MipFilter::None) l.level0 = l.level1 = 0;
  if (mip != MipFilter::Linear) l.fraction = 0.0f;
  return l;
}

[[gnu::always_inline]] inline glm::vec4 sample_soa(const TextureView& image, const Axes& ax, const Sampler& smp, bool srgb, float s, float t,
                     const ReadPlan& plan) {
  const glm::vec4 c0 = filter_soa(image, ax, smp, srgb, plan.filter, plan.emulate_nearest, plan.level0, s, t);
  if (!plan.mip_lerp) return c0;
  return lerpf(plan.fraction, c0, filter_soa(image, ax, smp, srgb, plan.filter, plan.emulate_nearest, plan.level1, s, t));
}

[[gnu::always_inline]] inline glm::vec4 sample_aos(const TextureView& image, const Axes& ax, const Sampler& smp, float s, float t,
                                                   const ReadPlan& plan) {
  Texel8 c = filter_aos(image, ax, smp, plan.filter, plan.level0, s, t);
  if (plan.mip_lerp) {  // else lerp8(f8, c, c) = c
    const int f8 = trunc_to_int(plan.fraction * 256.0f);  // fptosi, 0..255
    c = lerp8(f8, c, filter_aos(image, ax, smp, plan.filter, plan.level1, s, t));
  }
  return {float(c[0]) * kInv255, float(c[1]) * kInv255, float(c[2]) * kInv255, float(c[3]) * kInv255};
}

// The float path's plan (section 3, "SoA").
ReadPlan float_path_plan(const TextureView& image, const Sampler& smp, const QuadLod& lod, const QuadLod& partner) {
  const MipFilter mip = effective_mip(image, smp);
  // A level read with a filter; with mip_lerp a second level and the mip filter's lerp towards it.
  // One level twice (l0 = l1, fraction 0, clamped): fma(0, c0 - c0, c0) = c0, not read again.
  auto at_levels = [&](Filter filter, bool emulate, const QuadLod& l, bool mip_lerp) {
    ReadPlan plan;
    plan.filter = filter, plan.emulate_nearest = emulate, plan.level0 = l.level0, plan.level1 = l.level1;
    plan.mip_lerp = mip_lerp && l.level1 != l.level0;
    plan.fraction = plan.mip_lerp ? std::max(l.fraction, 0.0f) : 0.0f;
    return plan;
  };
  if (smp.min == smp.mag) return at_levels(smp.min, false, minified_levels(lod, mip), mip == MipFilter::Linear);
  // lp_build_sample_general: linmask per quad; if either quad of the vector has it, the whole
  // vector runs the linear path.
  auto linmask = [&](const QuadLod& q) { return smp.min == Filter::Linear ? q.minified : !q.minified; };
  if (linmask(lod) || linmask(partner)) {
    const QuadLod levels = lod.minified ? minified_levels(lod, mip) : QuadLod{};
    const bool mip_lerp = mip == MipFilter::Linear && (lod.minified || partner.minified);
    return at_levels(Filter::Linear, !linmask(lod), levels, mip_lerp);
  }
  // True nearest: mip filter NONE if min is LINEAR (both quads magnified), else the real one.
  if (smp.min == Filter::Linear) return at_levels(Filter::Nearest, false, QuadLod{}, false);
  return at_levels(Filter::Nearest, false, minified_levels(lod, mip), mip == MipFilter::Linear);
}

// The 8-bit path's plan (section 4): a magnified quad of a min/mag switch reads its level with the
// mag filter and no mip filtering; else the min filter at the mip filter's levels.
ReadPlan aos_path_plan(const TextureView& image, const Sampler& smp, const QuadLod& lod) {
  ReadPlan plan;
  if (smp.min != smp.mag && !lod.minified) {
    plan.filter = smp.mag, plan.level0 = plan.level1 = lod.level0;
    return plan;
  }
  const MipFilter mip = effective_mip(image, smp);
  const QuadLod l = minified_levels(lod, mip);
  plan.filter = smp.min, plan.level0 = l.level0, plan.level1 = l.level1;
  plan.mip_lerp = mip == MipFilter::Linear && l.level1 != l.level0;
  plan.fraction = plan.mip_lerp ? l.fraction : 0.0f;
  return plan;
}

}  // namespace

TextureView texture_view(const TextureImage& image) {
  TextureView view;
  for (const MipLevel& l : image.levels) view.levels.push_back({l.width, l.height, l.rgba.data()});
  return view;
}

const float* srgb_decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> lut{};
    using K = SrgbDecode;
    for (int v = 0; v < 256; ++v) {
      const float x = float(v), x2 = x * x;
      lut[std::size_t(v)] = x <= K::kLinearUpTo ? x * K::kLow : std::fma(std::fma(x2, K::kC3, K::kC1), x, std::fma(x2, K::kC2, K::kC0));
    }
    return lut;
  }();
  return table.data();
}

ReadPlan read_plan(const TextureView& image, const Sampler& smp, bool srgb, const QuadLod& lod, const QuadLod& partner) {
  return reads_float_path(smp, srgb) ? float_path_plan(image, smp, lod, partner) : aos_path_plan(image, smp, lod);
}

void read_plans(const TextureView& image, const Sampler& smp, bool srgb, const QuadLod* lods, int quads, ReadPlan* out) {
  const bool switches = smp.min != smp.mag;
  for (int q = 0; q < quads; ++q) out[q] = read_plan(image, smp, srgb, lods[q], lods[switches ? q ^ 1 : q]);
}

bool reads_float_path(const Sampler& smp, bool srgb) {
  auto simple = [](Wrap wrap) { return wrap != Wrap::MirroredRepeat; };  // lp_is_simple_wrap_mode
  return srgb || !simple(smp.wrap_s) || !simple(smp.wrap_t);
}

// Each entry point is built twice, with FMA and without (as llvmpipe_pow is, core/shader_math.cpp):
// std::fma is one instruction in the first, a libm call in the baseline build (a fifth of a
// textured pixel's sampling, perf, checker), and both round once, so both give the same bits.
__attribute__((target_clones("fma", "default"))) QuadLod quad_lod(const TextureView& image, const Sampler& smp,
                                                                  const QuadCoords& q) {
  QuadLod out;
  const MipFilter mip = effective_mip(image, smp);
  if (smp.min == smp.mag && mip == MipFilter::None) return out;  // no LOD at all
  const int last = int(image.levels.size()) - 1;
  const float W = float(image.levels[0].width), H = float(image.levels[0].height);
  const float a = (q.s[1] - q.s[0]) * W, b = (q.s[2] - q.s[0]) * W;  // dsdx, dsdy
  const float c = (q.t[1] - q.t[0]) * H, d = (q.t[2] - q.t[0]) * H;  // dtdx, dtdy
  const float rx = a * a + c * c, ry = b * b + d * d;
  const float rho2 = std::max(rx, ry);
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(rho2);
  const int exponent = int((bits >> 23) & 255);
  if (mip != MipFilter::Linear) {  // lp_build_ilog2_sqrt: iround(log2 rho)
    out.minified = rho2 > 1.0f;
    if (mip == MipFilter::Nearest) out.level0 = out.level1 = std::clamp((exponent - 126) >> 1, 0, last);
    return out;
  }
  const float mantissa = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u);
  const float lod = (float(exponent - 128) + mantissa) * 0.5f;  // lp_build_fast_log2(rho2) / 2
  out.minified = lod > 0.0f;
  const float fl = std::floor(lod);
  int l0 = trunc_to_int(fl), l1 = l0 + 1;
  float f = lod - fl;
  if (l0 < 0) l0 = l1 = 0, f = 0.0f;
  if (l0 >= last) l0 = l1 = last, f = 0.0f;
  out.level0 = l0, out.level1 = l1, out.fraction = f;
  return out;
}

__attribute__((target_clones("fma", "default"))) glm::vec4 texel_spread(const TextureView& image, const Sampler& smp,
                                                                        bool srgb, float s, float t, float ds, float dt,
                                                                        const QuadLod& lod) {
  constexpr int kFarthest = 8;
  const int w0 = image.levels[0].width, h0 = image.levels[0].height;
  glm::vec4 lo(1.0f), hi(0.0f);
  for (const int level : {lod.level0, lod.level1}) {
    const TextureLevelView& l = image.levels[std::size_t(std::clamp(level, 0, int(image.levels.size()) - 1))];
    const int w = level_size(w0, level), h = level_size(h0, level);
    const float far_x = std::ceil(std::abs(ds) * float(w)), far_y = std::ceil(std::abs(dt) * float(h));
    if (!(far_x < float(kFarthest) && far_y < float(kFarthest))) return glm::vec4(1.0f);
    const int rx = 1 + int(far_x), ry = 1 + int(far_y);
    const int x = nearest_soa(s, w, power_of_two(w0), smp.wrap_s), y = nearest_soa(t, h, power_of_two(h0), smp.wrap_t);
    for (int dy = -ry; dy <= ry; ++dy)
      for (int dx = -rx; dx <= rx; ++dx) {
        const glm::vec4 c = decode(l, ((x + dx) % w + w) % w, ((y + dy) % h + h) % h, srgb);
        lo = glm::min(lo, c);
        hi = glm::max(hi, c);
      }
  }
  // A linear filter blends those texels with weights that move with the coordinates: by at most
  // d 256 + 1 of the 8-bit path's 1/256 steps an axis for a move of d texels (ui = rint(256 s w)
  // - 128, MESA-TEXTURES.md; the float path's weights move by d), so the read moves by at most
  // that share of the range, plus one 8-bit unit for each axis whose lerp's rounding can tip
  // (lerp8 rounds to an integer; a lerp whose weight stays, as the mip levels', moves its result by
  // at most its inputs' move). A nearest filter can step to the neighbouring texel, the whole range.
  if ((lod.minified ? smp.min : smp.mag) == Filter::Linear) {
    const int finest = std::clamp(std::min(lod.level0, lod.level1), 0, int(image.levels.size()) - 1);
    const float steps = (std::abs(ds) * float(level_size(w0, finest)) + std::abs(dt) * float(level_size(h0, finest))) * 256.0f + 2.0f;
    return glm::min(hi - lo, (hi - lo) * (steps / 256.0f) + glm::vec4(2.0f / 255.0f));
  }
  return hi - lo;
}

__attribute__((target_clones("fma", "default"))) glm::vec4 sample_texture(const TextureView& image, const Sampler& smp,
                                                                          bool srgb, float s, float t, const QuadLod& lod,
                                                                          const QuadLod& partner) {
  const int w = image.levels[0].width, h = image.levels[0].height;
  const Axes ax{w, h, power_of_two(w), power_of_two(h)};
  if (!reads_float_path(smp, srgb)) return sample_aos(image, ax, smp, s, t, aos_path_plan(image, smp, lod));
  return sample_soa(image, ax, smp, srgb, s, t, float_path_plan(image, smp, lod, partner));
}

}  // namespace pcphong
