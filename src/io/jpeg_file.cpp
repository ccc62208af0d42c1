// JPEG decoding through libjpeg (libjpeg-turbo on Debian), from memory. The only file that
// includes libjpeg.
#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>

#include "io/image_formats.h"

namespace pcphong {
namespace {

// libjpeg reports a fatal error through error_exit; it longjmps back with the message kept.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_error(j_common_ptr info) {
  auto* e = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}
void on_message(j_common_ptr, int) {}  // warnings (corrupt data it recovers from) are not printed

// Reads the header and, with `rgba`, the pixels. Every C++ object is made before setjmp: a longjmp
// crosses only plain data.
std::string read(const std::uint8_t* bytes, std::size_t size, int& width, int& height, std::vector<std::uint8_t>* rgba) {
  jpeg_decompress_struct info{};
  ErrorManager errors{};
  info.err = jpeg_std_error(&errors.base);
  errors.base.error_exit = on_error;
  errors.base.emit_message = on_message;
  std::vector<std::uint8_t> row;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&info);
    return errors.message;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  width = int(info.image_width);
  height = int(info.image_height);
  if (rgba) {
    info.out_color_space = JCS_RGB;  // grey and YCbCr converted by libjpeg
    jpeg_start_decompress(&info);
    rgba->assign(std::size_t(width) * std::size_t(height) * 4, 255);
    row.resize(std::size_t(width) * 3);
    while (info.output_scanline < info.output_height) {
      const std::size_t y = info.output_scanline;
      JSAMPROW rows[1] = {row.data()};
      jpeg_read_scanlines(&info, rows, 1);
      std::uint8_t* out = rgba->data() + y * std::size_t(width) * 4;
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c) out[std::size_t(x) * 4 + std::size_t(c)] = row[std::size_t(x) * 3 + std::size_t(c)];
    }
    jpeg_finish_decompress(&info);
  }
  jpeg_destroy_decompress(&info);
  return {};
}

}  // namespace

std::string jpeg_size(const std::uint8_t* bytes, std::size_t size, int& width, int& height) {
  return read(bytes, size, width, height, nullptr);
}

std::string decode_jpeg(const std::uint8_t* bytes, std::size_t size, int& width, int& height, std::vector<std::uint8_t>& rgba) {
  return read(bytes, size, width, height, &rgba);
}

}  // namespace pcphong
