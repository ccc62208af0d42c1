// The file formats behind image_io.cpp and texture_files.cpp, each in the one file that includes
// its library: PNG through libpng (png_file.cpp), JPEG through libjpeg (jpeg_file.cpp), OpenEXR
// through the OpenEXR library (exr_file.cpp). Each
// writes to the path it is given (image_io.cpp passes a temporary name and renames it into place)
// and returns an empty string on success, else the reason.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pcphong {

using TextMetadata = std::map<std::string, std::string>;

// 8-bit RGBA, rows top to bottom; metadata as tEXt chunks.
std::string write_png_file(const std::string& path, int width, int height, const std::uint8_t* rgba,
                           const TextMetadata& metadata);
// Any PNG as 8-bit RGBA top-down (libpng's conversions: palette, grey, 16-bit, no alpha -> 255).
std::string read_png_file(const std::string& path, int& width, int& height, std::vector<std::uint8_t>& rgba);

// The size of an encoded PNG or JPEG from its header, without decoding it (empty string on
// success, else the reason), and its decoding to 8-bit RGBA, rows top down (grey, palette, 16-bit
// and no alpha converted as libpng and libjpeg convert them; alpha 255 where there is none).
// 8-bit RGBA (rows top down) as PNG bytes in memory.
std::string encode_png(int width, int height, const std::uint8_t* rgba, std::vector<std::uint8_t>& png);
std::string png_size(const std::uint8_t* bytes, std::size_t size, int& width, int& height);
std::string decode_png(const std::uint8_t* bytes, std::size_t size, int& width, int& height, std::vector<std::uint8_t>& rgba);
std::string jpeg_size(const std::uint8_t* bytes, std::size_t size, int& width, int& height);
std::string decode_jpeg(const std::uint8_t* bytes, std::size_t size, int& width, int& height, std::vector<std::uint8_t>& rgba);

// 32-bit float RGBA, rows top to bottom; metadata as string attributes.
std::string write_exr_file(const std::string& path, int width, int height, const float* rgba,
                           const TextMetadata& metadata);

}  // namespace pcphong
