// The data behind the report's pixel inspector, one script per case (report/html/report.js reads
// it): a page opened from file:// may not read the pixels of its own PNGs, so the values travel
// in a <script>. Planes, rows top-down: Mesa RGBA8, CPU RGBA8, the model's bound in 1/100 LSB
// (uint16, little endian, capped at 65535), and the pixel's class (compare.h, PixelClass), all
// zlib-compressed and base64-encoded. The only file that includes zlib is inspector_data.cpp.
#pragma once
#include <string>

#include "core/image.h"

namespace pcphong {

void write_inspector_data(const std::string& path, const std::string& case_name, const Image& mesa, const Image& cpu);

}  // namespace pcphong
