#include "io/image_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

namespace pcphong {
namespace {

namespace fs = std::filesystem;

// A temporary name beside the target that keeps its extension, so OpenImageIO picks the format.
std::string temporary_name(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / ("." + p.stem().string() + ".tmp" + std::to_string(getpid()) + p.extension().string())).string();
}

void publish(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw ImageFileError(path + ": cannot write the file (" + ec.message() + ")");
  }
}

void write_pixels(const std::string& path, const OIIO::ImageSpec& spec, const void* data, OIIO::TypeDesc type) {
  const std::string tmp = temporary_name(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageFileError(path + ": unsupported image format (use .png or .exr)");
  if (!out->open(tmp, spec) || !out->write_image(type, data) || !out->close()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw ImageFileError(path + ": cannot write the file (" + out->geterror() + ")");
  }
  publish(tmp, path);
}

void add_metadata(OIIO::ImageSpec& spec, const std::map<std::string, std::string>& metadata) {
  spec.attribute("Software", "pcphong " PCPHONG_VERSION);
  for (const auto& [key, value] : metadata) spec.attribute("pcphong:" + key, value);
}

}  // namespace

void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
                 const std::map<std::string, std::string>& metadata) {
  OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  add_metadata(spec, metadata);
  write_pixels(path, spec, rgba.data(), OIIO::TypeDesc::UINT8);
}

void write_image(const std::string& path, const Image& image) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".exr") {
    std::vector<float> top_down(image.pixel_count() * 4);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 4; ++c)
          top_down[(std::size_t(y) * image.width + x) * 4 + c] = image.colour(image.index(x, image.height - 1 - y))[c];
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    add_metadata(spec, image.metadata);
    write_pixels(path, spec, top_down.data(), OIIO::TypeDesc::FLOAT);
    return;
  }
  if (ext != ".png") throw ImageFileError(path + ": unsupported image format (use .png or .exr)");
  write_rgba8(path, image.width, image.height, to_rgba8_top_down(image), image.metadata);
}

std::vector<std::uint8_t> read_rgba8(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw ImageFileError(path + ": cannot read the image");
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4, 255);
  const int channels = std::min(spec.nchannels, 4);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, rgba.data(), 4))
    throw ImageFileError(path + ": cannot read the image (" + in->geterror() + ")");
  return rgba;
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = temporary_name(path);
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw ImageFileError(path + ": cannot write the file");
    }
  }
  publish(tmp, path);
}

std::string read_text_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ImageFileError(path + ": cannot read the file");
  std::ostringstream text;
  text << f.rdbuf();
  return text.str();
}

}  // namespace pcphong
