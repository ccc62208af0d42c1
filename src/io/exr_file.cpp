// OpenEXR files: four 32-bit float channels, metadata as string attributes. The only file that
// includes the OpenEXR library.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <exception>

#include "io/image_formats.h"

namespace pcphong {

std::string write_exr_file(const std::string& path, int width, int height, const float* rgba,
                           const TextMetadata& metadata) {
  try {
    Imf::Header header(width, height);
    const char* names[4] = {"R", "G", "B", "A"};
    for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : metadata) header.insert(key, Imf::StringAttribute(value));
    Imf::FrameBuffer frame;
    const std::size_t pixel = 4 * sizeof(float), row = pixel * std::size_t(width);
    for (int c = 0; c < 4; ++c)
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(rgba + c)), pixel, row));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(height);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

}  // namespace pcphong
