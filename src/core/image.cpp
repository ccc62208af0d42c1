#include "core/image.h"

#include <cmath>

namespace pcphong {

Image::Image(int w, int h)
    : width(w), height(h), rgba(pixel_count(), glm::vec4(0.0f)), depth(pixel_count(), 1.0f),
      covered(pixel_count(), 0) {}

std::uint8_t to_unorm8(float v) {
  if (!(v > 0.0f)) return 0;  // also maps NaN to 0
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::nearbyint(v * 255.0f));
}

std::vector<std::uint8_t> to_rgba8_top_down(const Image& image) {
  std::vector<std::uint8_t> out(image.pixel_count() * 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t src = image.index(x, y);
      std::uint8_t* dst = &out[(std::size_t(image.height - 1 - y) * image.width + x) * 4];
      for (int c = 0; c < 4; ++c) dst[c] = to_unorm8(image.rgba[src][c]);
    }
  }
  return out;
}

}  // namespace pcphong
