// The two file formats behind image_io.cpp, each in the one file that includes its library:
// PNG through libpng (png_file.cpp), OpenEXR through the OpenEXR library (exr_file.cpp). Each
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

// 32-bit float RGBA, rows top to bottom; metadata as string attributes.
std::string write_exr_file(const std::string& path, int width, int height, const float* rgba,
                           const TextMetadata& metadata);

}  // namespace pcphong
