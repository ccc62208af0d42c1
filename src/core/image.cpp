#include "core/image.h"

#include <algorithm>
#include <cmath>

namespace pcphong {

Image::Image(int w, int h, ColourFormat f) { reset(w, h, f); }

void Image::reset(int w, int h, ColourFormat f) {
  resize(w, h, f);
  covered.resize(pixel_count());
  clear(0, pixel_count());
}

void Image::resize(int w, int h, ColourFormat f) {
  width = w;
  height = h;
  format = f;
  const std::size_t n = pixel_count();
  if (f == ColourFormat::Float) {
    rgba.resize(n);
    FrameArray<Rgba8>().swap(rgba8);
  } else {
    rgba8.resize(n);
    FrameArray<glm::vec4>().swap(rgba);
  }
  depth.resize(n);
  covered.clear();  // sized by the readback that fills it (capacity kept: no allocation a frame)
  error_bound_lsb.clear();
  texture_bound_lsb.clear();
  primitive.clear();
  metadata.clear();
}

void Image::clear(std::size_t begin, std::size_t end) {
  if (format == ColourFormat::Float) std::fill(rgba.begin() + std::ptrdiff_t(begin), rgba.begin() + std::ptrdiff_t(end), glm::vec4(0.0f));
  else std::fill(rgba8.begin() + std::ptrdiff_t(begin), rgba8.begin() + std::ptrdiff_t(end), Rgba8{});
  std::fill(depth.begin() + std::ptrdiff_t(begin), depth.begin() + std::ptrdiff_t(end), 1.0f);
  if (!covered.empty()) std::fill(covered.begin() + std::ptrdiff_t(begin), covered.begin() + std::ptrdiff_t(end), std::uint8_t(0));
}

void fill_coverage_from_alpha(Image& image) {
  const std::size_t n = image.pixel_count();
  image.covered.resize(n);
  std::uint8_t* covered = image.covered.data();
  if (image.format == ColourFormat::Float) {
    const glm::vec4* rgba = image.rgba.data();
    for (std::size_t i = 0; i < n; ++i) covered[i] = rgba[i].a > 0.0f;
  } else {
    const Rgba8* rgba8 = image.rgba8.data();
    for (std::size_t i = 0; i < n; ++i) covered[i] = rgba8[i].a != 0;
  }
}

glm::vec4 Image::colour(std::size_t i) const {
  if (format == ColourFormat::Float) return rgba[i];
  const Rgba8 c = rgba8[i];
  return glm::vec4(c.r, c.g, c.b, c.a) / 255.0f;
}

glm::vec4 from_rgba8(const Rgba8& c) { return glm::vec4(float(c.r), float(c.g), float(c.b), float(c.a)) / 255.0f; }

std::vector<std::uint8_t> to_rgba8_top_down(const Image& image) {
  std::vector<std::uint8_t> out(image.pixel_count() * 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t src = image.index(x, y);
      const Rgba8 c = image.format == ColourFormat::Unorm8 ? image.rgba8[src] : to_rgba8(image.rgba[src]);
      std::uint8_t* dst = &out[(std::size_t(image.height - 1 - y) * image.width + x) * 4];
      dst[0] = c.r;
      dst[1] = c.g;
      dst[2] = c.b;
      dst[3] = c.a;
    }
  }
  return out;
}

}  // namespace pcphong
