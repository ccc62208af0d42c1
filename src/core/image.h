// A rendered frame as both renderers return it: RGBA colour (float, or 8-bit as an RGBA8 target
// holds it), window depth and, once read back, a coverage bit per pixel. Rows follow GL window coordinates: row 0 is
// the bottom row (glReadPixels order).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame_memory.h"

namespace pcphong {

// Which triangle wrote a pixel: its index in the mesh (GLSL gl_PrimitiveID of that draw) and the
// scene instance it belongs to. PrimitiveId::kNone where nothing was drawn.
struct PrimitiveId {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::uint32_t primitive = kNone, instance = kNone;
  bool operator==(const PrimitiveId&) const = default;
};

// One pixel of an RGBA8 target.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Rgba8&) const = default;
};

// Float: what comparisons of unrounded colour and EXR files need. Unorm8: what the comparison reads
// (it compares 8-bit values), a quarter of the memory traffic; the renderers' fast path.
enum class ColourFormat { Float, Unorm8 };

struct Image {
  int width = 0;
  int height = 0;
  ColourFormat format = ColourFormat::Float;
  FrameArray<glm::vec4> rgba;          // Float: unclamped, as glReadPixels(GL_FLOAT) returns it
  FrameArray<Rgba8> rgba8;             // Unorm8: as glReadPixels(GL_UNSIGNED_BYTE) returns it
  FrameArray<float> depth;             // window depth in [0, 1]; 1 where nothing was drawn
  // 1 where a fragment was written. Both renderers clear alpha to 0 and write alpha 1 (the GLSL
  // shader, shade.cpp), so alpha is coverage, as in a GL framebuffer: frames are drawn without this
  // array (llvmpipe has none; the CPU renderer no longer clears and writes a byte a pixel for it)
  // and the readback fills it from alpha (fill_coverage_from_alpha). Empty in a frame a renderer
  // has drawn and not yet read back (CpuRenderer::render_list, the plug-in's lent frame).
  FrameArray<std::uint8_t> covered;
  std::map<std::string, std::string> metadata;  // renderer, GL strings, model, timings
  // CPU renderer with RenderOptions::record_bounds: per pixel, the analytic bound (LSB) of its
  // colour error against the exact model, from the span that wrote it. Empty otherwise.
  FrameArray<float> error_bound_lsb;
  // Where error_bound_lsb is: the part of each pixel's bound that its material inputs' reads
  // (another texel or weight, the colour's spread) add to the lighting's; 0 on draws without them.
  // compare tells by it which differences need a texture read to explain them (PixelClass::Texel).
  FrameArray<float> texture_bound_lsb;
  // With RenderOptions::record_primitives: per pixel, the triangle that wrote it. Empty otherwise.
  FrameArray<PrimitiveId> primitive;

  Image() = default;
  Image(int w, int h, ColourFormat f = ColourFormat::Float);
  // Makes this a cleared w x h frame (colour 0, depth 1, nothing covered, no bounds or primitive
  // ids), as glClear does, reusing its storage when it already has that size: a renderer that
  // draws frame after frame into one Image does not allocate (or fault in) its pages again.
  void reset(int w, int h, ColourFormat f);
  // The same in two steps, so that threads can share the clear: size the storage (contents
  // undefined; coverage left empty, for the readback to fill), then clear pixels [begin, end) each.
  void resize(int w, int h, ColourFormat f);
  void clear(std::size_t begin, std::size_t end);  // coverage too, where the image holds it
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
  std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
  // Pixel i's colour in float whatever the format (8-bit values v as v / 255).
  glm::vec4 colour(std::size_t i) const;
};

// Float to UNORM8 as GL converts colour for an 8-bit target (GL 4.6 core spec. 2.3.5.2): clamp to
// [0, 1], multiply by 255, round to nearest with ties to even (llvmpipe: rint, MESA.md).
inline std::uint8_t to_unorm8(float v) {
  if (!(v > 0.0f)) return 0;  // also maps NaN to 0
  if (v >= 1.0f) return 255;
  // nearbyint(v * 255) for v * 255 in (0, 255): adding and taking away 2^23 rounds to the
  // nearest integer, ties to even, in the default rounding mode, as nearbyint does; nearbyint itself
  // is a libm call in the baseline build (it keeps the inexact flag), 19 % of a textured frame's
  // shading on checker at 1080p (perf). Inline: a call a channel was a tenth of rate:N's textured
  // frame on checker (perf).
  constexpr float kTwo23 = 8388608.0f;
  return static_cast<std::uint8_t>((v * 255.0f + kTwo23) - kTwo23);
}

// to_unorm8 of each channel.
inline Rgba8 to_rgba8(const glm::vec4& c) { return {to_unorm8(c.r), to_unorm8(c.g), to_unorm8(c.b), to_unorm8(c.a)}; }
// An 8-bit value as GL reads it back into float: c / 255.
glm::vec4 from_rgba8(const Rgba8& c);

// covered = 1 where the colour's alpha is above 0, else 0 (sized to the image): the readback's
// coverage (Image::covered).
void fill_coverage_from_alpha(Image& image);

// The 8-bit RGBA bytes of an image, rows top to bottom (file order), alpha 0 where uncovered.
std::vector<std::uint8_t> to_rgba8_top_down(const Image& image);

}  // namespace pcphong
