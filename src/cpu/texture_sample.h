// Stage 6, shade: a texture read, texture(sampler2D, uv) in a GLSL 3.30 fragment shader, as
// Mesa 22.3's llvmpipe answers it bit for bit (../shared/guides/MESA-TEXTURES.md, whose section
// numbers the comments cite): the LOD of each 2x2 quad from its top-left pixel's neighbours, the
// 8-bit fixed-point path for linear RGBA8 with REPEAT or CLAMP_TO_EDGE, the float path for sRGB
// and MIRRORED_REPEAT.
#pragma once
#include <bit>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene.h"

namespace pcphong {

// A texture's levels as the sampler reads them, lent from a TextureImage or from a plug-in scene's
// pcphong_texture (the texels are not copied).
struct TextureLevelView {
  int width = 0, height = 0;
  const std::uint8_t* rgba = nullptr;
};
struct TextureView {
  std::vector<TextureLevelView> levels;
};
TextureView texture_view(const TextureImage& image);

// A quad's texture coordinates at its top-left, top-right and bottom-left pixels (section 2:
// llvmpipe's TL is the pixel of even x and even y in GL window coordinates of an FBO; TR is
// x + 1, BL is y + 1), from which its implicit LOD is found.
struct QuadCoords {
  float s[3], t[3];  // TL, TR, BL
};

// One quad's LOD decision (section 3): whether it is minified, its levels and the fraction
// between them (0 unless the mip filter is LINEAR).
struct QuadLod {
  bool minified = false;
  int level0 = 0, level1 = 0;
  float fraction = 0.0f;
};

// The quad's LOD for this image and sampler; `needed` is false when llvmpipe computes none
// (min == mag and no mip filter): the base level, magnified.
QuadLod quad_lod(const TextureView& image, const Sampler& sampler, const QuadCoords& quad);

// texture() at (s, t) for a pixel of quad `lod`; `partner` is the other quad of its 4x2 block
// (x = 0 mod 4, y = 0 mod 2: one 8-wide vector), which the float path's choice between min and
// mag filters looks at (section 3, "SoA"). `srgb`: the image is GL_SRGB8_ALPHA8, else GL_RGBA8.
glm::vec4 sample_texture(const TextureView& image, const Sampler& sampler, bool srgb, float s, float t,
                         const QuadLod& lod, const QuadLod& partner);

// Whether llvmpipe reads this image and sampler on its float path (lp_is_simple_wrap_mode, section
// 4): sRGB or MIRRORED_REPEAT; else the 8-bit one.
bool reads_float_path(const Sampler& sampler, bool srgb);

// What a read does for a pixel of quad `lod` whose 4x2 block's other quad is `partner`: the filter,
// the level read and, with mip_lerp, a second level lerped towards by `fraction`. On the float path
// (section 3, "SoA"; `emulate_nearest`: the linear filter run with its weights forced to
// w > 0.5 ? 1 : 0, for a pixel that wants nearest in a vector that runs linear) the lerp's weight
// is max(fraction, 0); on the 8-bit path (section 4: a magnified quad of a min/mag switch reads
// its level with the mag filter, no mip filter) it is trunc(fraction * 256). sample_texture
// follows it; the wide reads (texture_sample_wide-inl.h) take a run of pixels of alike plans, their
// fractions their own.
// The two flags lie apart: side by side, GCC compared them (alike) as one 16-bit word, loaded just
// after read_plans stored them as two bytes, and waited for the stores to retire (a tenth of the
// planning's samples, perf, Duck and Suzanne).
struct ReadPlan {
  Filter filter = Filter::Nearest;
  bool emulate_nearest = false;
  int level0 = 0;
  bool mip_lerp = false;
  int level1 = 0;
  float fraction = 0.0f;
  // Pixels of plans alike share a run (their fractions may differ).
  bool alike(const ReadPlan& o) const {
    return filter == o.filter && emulate_nearest == o.emulate_nearest && mip_lerp == o.mip_lerp && level0 == o.level0 &&
           (!mip_lerp || level1 == o.level1);
  }
};
ReadPlan read_plan(const TextureView& image, const Sampler& sampler, bool srgb, const QuadLod& lod, const QuadLod& partner);
// read_plan of each quad [0, quads) of a row whose first quad starts a 4x2 block: quad q's partner
// is q ^ 1 (its block's other quad) where the sampler switches between min and mag filters. One
// call a row: a call a quad, its plan returned through memory, cost a textured pixel 7 % (perf,
// MultiUVTest).
void read_plans(const TextureView& image, const Sampler& sampler, bool srgb, const QuadLod* lods, int quads, ReadPlan* out);

// The reads a vector of pixels at a time (texture_sample_wide-inl.h, the chosen target's:
// ShadeStaging::sample_run): sample_texture of pixels [0, n) whose plans (read_plan) are alike,
// pixel j at (s[j], t[j]) with its plan's fraction fraction[j], into out[0..3][j], bit for bit. Each
// array holds a vector's room past n (16 floats), which it reads and writes.
using WideTextureReads = void (*)(const TextureView& image, const Sampler& sampler, bool srgb, const ReadPlan& plan,
                                  const float* s, const float* t, const float* fraction, int n, float* const out[4]);

// A triangle's planes of 1/w and of one set of texture coordinates (setup.h's PlaneT: a0, dadx,
// dady), from which each quad's coordinates and LOD are found (quad_lod).
struct CoordPlanes {
  float oow[3], s[3], t[3];
  bool perspective;  // s and t are over w, divided per pixel by the 1/w plane
};

// quad_lod of `quads` quads of row qy whose top-left pixels are qx0, qx0 + 2, ..., their
// coordinates from the planes as shade_inputs.cpp's quad_coords takes them, a vector of quads at a
// time (texture_sample_wide-inl.h, the chosen target's: ShadeStaging::quad_lods), bit for bit, into
// out[0 .. quads). `out` holds a vector's room past quads (16).
using WideQuadLods = void (*)(const CoordPlanes& planes, const TextureView& image, const Sampler& sampler, int qx0, int qy,
                              int quads, QuadLod* out);

// How far the value read at (s, t) can move when the coordinates move by up to (ds, dt), per
// channel: the range (max - min) of the decoded texels within 1 + that distance in texels of the
// texel nearest (s, t), at each level the read uses (the LOD stays: every model takes it from the
// planes). A rounding-sized difference in (s, t) can land the read on a neighbouring texel or
// weight, a t_w error as far as it moves the coordinates: the texture term of the error bound
// (docs/textures.md). With a linear filter, the range times the share of it the weights can move,
// (256 (|ds| w + |dt| h) + 2) / 256 at the finest level read, plus the 2 / 255 the 8-bit lerps'
// rounding can add, at most the range. Beyond 8 texels, the whole range (1).
glm::vec4 texel_spread(const TextureView& image, const Sampler& sampler, bool srgb, float s, float t, float ds, float dt,
                       const QuadLod& lod);

// The 256 values llvmpipe's sRGB decode gives (section 5; MESA-SRGB-DECODE.txt): of x = float(c),
// x <= 15 ? x * low : fma(fma(x^2, c3, c1), x, fma(x^2, c2, c0)), with these constants (the wide
// float path computes it from them too).
struct SrgbDecode {
  static constexpr float kLow = std::bit_cast<float>(0x39A32D56u);  // fl(1 / (12.6 * 255))
  static constexpr float kC0 = std::bit_cast<float>(0x3B16BB99u), kC1 = std::bit_cast<float>(0x37456107u);
  static constexpr float kC2 = std::bit_cast<float>(0x3732EE61u), kC3 = std::bit_cast<float>(0x329C092Bu);
  static constexpr float kLinearUpTo = 15.0f;
};
const float* srgb_decode_table();

}  // namespace pcphong
