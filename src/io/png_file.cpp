// PNG files through libpng's simplified API for reading, and its full API for writing (the
// simplified one writes no text chunks). The only file that includes libpng.
#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/image_formats.h"

namespace pcphong {
namespace {

// libpng reports errors by longjmp; the message is kept here for the caller.
void on_error(png_structp png, png_const_charp message) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), 256, "%s", message);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Every C++ object is made before setjmp and destroyed after it: a longjmp crosses only this.
bool write_rows(std::FILE* f, int width, int height, png_bytep* rows, png_text* texts, int text_count, char* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (text_count > 0) png_set_text(png, info, texts, text_count);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string write_png_file(const std::string& path, int width, int height, const std::uint8_t* rgba,
                           const TextMetadata& metadata) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(rgba + std::size_t(y) * std::size_t(width) * 4);
  std::vector<std::string> keys;  // PNG keywords are 1-79 Latin-1 characters
  for (const auto& [key, value] : metadata) keys.push_back(key.substr(0, 79));
  std::vector<png_text> texts;
  std::size_t k = 0;
  for (const auto& [key, value] : metadata) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = const_cast<png_charp>(keys[k++].c_str());
    t.text = const_cast<png_charp>(value.c_str());
    t.text_length = value.size();
    texts.push_back(t);
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return std::strerror(errno);
  char error[256] = "libpng could not write the image";
  const bool written = write_rows(f, width, height, rows.data(), texts.data(), int(texts.size()), error);
  const bool closed = std::fclose(f) == 0;
  if (!written) return error;
  if (!closed) return "the file could not be completed";
  return {};
}

namespace {

// The second half of a simplified-API read begun on `image` (from a file or from memory): the
// pixels as 8-bit RGBA, top-down.
std::string finish_rgba_read(png_image& image, int& width, int& height, std::vector<std::uint8_t>& rgba) {
  image.format = PNG_FORMAT_RGBA;
  width = int(image.width);
  height = int(image.height);
  rgba.assign(PNG_IMAGE_SIZE(image), 0);
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    return message;
  }
  return {};
}

}  // namespace

std::string read_png_file(const std::string& path, int& width, int& height, std::vector<std::uint8_t>& rgba) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return image.message;
  return finish_rgba_read(image, width, height, rgba);
}

std::string encode_png(int width, int height, const std::uint8_t* rgba, std::vector<std::uint8_t>& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width);
  image.height = png_uint_32(height);
  image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, rgba, 0, nullptr)) return image.message;
  png.resize(size);
  if (!png_image_write_to_memory(&image, png.data(), &size, 0, rgba, 0, nullptr)) return image.message;
  png.resize(size);
  return {};
}

std::string png_size(const std::uint8_t* bytes, std::size_t size, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes, size)) return image.message;
  width = int(image.width);
  height = int(image.height);
  png_image_free(&image);
  return {};
}

std::string decode_png(const std::uint8_t* bytes, std::size_t size, int& width, int& height, std::vector<std::uint8_t>& rgba) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes, size)) return image.message;
  return finish_rgba_read(image, width, height, rgba);
}

}  // namespace pcphong
