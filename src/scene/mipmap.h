// The mip chain pcphong builds for every texture image (core/scene.h, TextureImage), which both
// renderers sample: the Mesa reference uploads each level rather than calling glGenerateMipmap,
// whose sRGB and odd-size levels depend on llvmpipe's blitter (MESA-TEXTURES.md, section 6).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.h"

namespace pcphong {

// Levels 0 .. floor(log2(max(width, height))): level 0 is `rgba` (width x height RGBA8, rows as
// stored), and each next level max(1, w / 2) x max(1, h / 2), texel (i, j) the 2x2 box of the
// level above at (2i, 2j) .. (2i + 1, 2j + 1) (clamped where that level is 1 wide or high), each
// channel avg(avg(T00, T10), avg(T01, T11)) with avg(a, b) = (a + b + 1) >> 1: what llvmpipe's
// glGenerateMipmap computes for an exact 2:1 reduction of RGBA8 (MESA-TEXTURES.md, section 6).
// An odd size drops its last row or column, as a box filter of the floor size does. The 8-bit
// values are averaged as stored, sRGB ones too, as GL's RGBA8 mipmapping does: one rule for every
// image, which both sides then sample.
TextureImage mip_chain(std::string name, int width, int height, std::vector<std::uint8_t> rgba);

}  // namespace pcphong
