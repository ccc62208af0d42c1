#include "io/texture_files.h"

#include <cstring>

#include "io/image_formats.h"
#include "scene/gltf_io.h"
#include "scene/mipmap.h"

namespace pcphong {
namespace {

enum class Format { Png, Jpeg, Unknown };

// By the file's magic bytes, not by its name or MIME type, which files get wrong.
Format format_of(const std::vector<std::uint8_t>& b) {
  static const std::uint8_t png[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return Format::Png;
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return Format::Jpeg;
  return Format::Unknown;
}

}  // namespace

void decode_scene_images(Scene& scene, const std::string& path) {
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    TextureImage& image = scene.images[i];
    if (!image.levels.empty() || image.encoded.empty()) {
      if (image.levels.empty()) throw SceneError(path + ": image " + std::to_string(i) + " ('" + image.name + "'): empty (0 bytes)");
      continue;
    }
    auto fail = [&](const std::string& cause) {
      throw SceneError(path + ": image " + std::to_string(i) + " ('" + image.name + "'): " + cause);
    };
    const Format format = format_of(image.encoded);
    if (format == Format::Unknown) fail("not a PNG or JPEG file");
    const std::uint8_t* bytes = image.encoded.data();
    const std::size_t size = image.encoded.size();
    int width = 0, height = 0;
    std::string error = format == Format::Png ? png_size(bytes, size, width, height) : jpeg_size(bytes, size, width, height);
    if (!error.empty()) fail(error);
    if (width <= 0 || height <= 0) fail("empty (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    if (width > kMaxTextureSide || height > kMaxTextureSide || (long long)width * height > kMaxTexturePixels)
      fail(std::to_string(width) + "x" + std::to_string(height) + " is too large (at most " + std::to_string(kMaxTextureSide) +
           " a side and " + std::to_string(kMaxTexturePixels) + " pixels)");
    std::vector<std::uint8_t> rgba;
    error = format == Format::Png ? decode_png(bytes, size, width, height, rgba) : decode_jpeg(bytes, size, width, height, rgba);
    if (!error.empty()) fail(error);
    image = mip_chain(image.name, width, height, std::move(rgba));
  }
}

std::vector<std::uint8_t> png_of(const MipLevel& level) {
  std::vector<std::uint8_t> png;
  const std::string error = encode_png(level.width, level.height, level.rgba.data(), png);
  if (!error.empty()) throw SceneError("PNG encoding: " + error);
  return png;
}

}  // namespace pcphong
