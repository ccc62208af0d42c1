// Image files: PNG (libpng) and OpenEXR, through image_formats.h.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"

namespace pcphong {

struct ImageFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes a render: 8-bit PNG (converted as GL does, core/image.h) or float EXR, chosen by the
// extension, with the image's metadata as text attributes. The file appears only when complete
// (written to a temporary name beside it, then renamed). Throws ImageFileError.
void write_image(const std::string& path, const Image& image);

// Writes 8-bit RGBA bytes (top-down rows) as PNG, atomically, with text metadata.
void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
                 const std::map<std::string, std::string>& metadata = {});

// Reads a PNG as 8-bit RGBA top-down; for tests and tools.
std::vector<std::uint8_t> read_rgba8(const std::string& path, int& width, int& height);

// Writes text atomically (temporary name, then rename). Throws ImageFileError.
void write_text_file(const std::string& path, const std::string& text);
// The whole file. Throws ImageFileError naming it when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace pcphong
