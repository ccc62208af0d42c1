#include "scene/mipmap.h"

#include <algorithm>
#include <stdexcept>

namespace pcphong {
namespace {

MipLevel half(const MipLevel& up) {
  MipLevel down;
  down.width = std::max(1, up.width / 2);
  down.height = std::max(1, up.height / 2);
  down.rgba.resize(std::size_t(down.width) * std::size_t(down.height) * 4);
  auto texel = [&](int x, int y, int c) {
    return int(up.rgba[(std::size_t(std::min(y, up.height - 1)) * std::size_t(up.width) + std::size_t(std::min(x, up.width - 1))) * 4 + std::size_t(c)]);
  };
  auto avg = [](int a, int b) { return (a + b + 1) >> 1; };
  for (int j = 0; j < down.height; ++j)
    for (int i = 0; i < down.width; ++i)
      for (int c = 0; c < 4; ++c) {
        const int top = avg(texel(2 * i, 2 * j, c), texel(2 * i + 1, 2 * j, c));
        const int bottom = avg(texel(2 * i, 2 * j + 1, c), texel(2 * i + 1, 2 * j + 1, c));
        down.rgba[(std::size_t(j) * std::size_t(down.width) + std::size_t(i)) * 4 + std::size_t(c)] = std::uint8_t(avg(top, bottom));
      }
  return down;
}

}  // namespace

TextureImage mip_chain(std::string name, int width, int height, std::vector<std::uint8_t> rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != std::size_t(width) * std::size_t(height) * 4)
    throw std::invalid_argument("image " + name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                                " does not match its " + std::to_string(rgba.size()) + " bytes");
  TextureImage image;
  image.name = std::move(name);
  image.levels.push_back({width, height, std::move(rgba)});
  while (image.levels.back().width > 1 || image.levels.back().height > 1) image.levels.push_back(half(image.levels.back()));
  return image;
}

}  // namespace pcphong
