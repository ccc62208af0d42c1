#include "io/image_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "io/image_formats.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;

// A temporary name beside the target that keeps its extension.
std::string temporary_name(const std::string& path) {
  const fs::path p(path);
  std::string name = ".";  // appended, not "." + string: GCC 12 warns falsely of the latter (-Wrestrict)
  name.append(p.stem().string()).append(".tmp").append(std::to_string(getpid())).append(p.extension().string());
  return (p.parent_path() / name).string();
}

void publish(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw ImageFileError(path + ": cannot write the file (" + ec.message() + ")");
  }
}

// The metadata as both formats store it: Software, then pcphong:<key> for each entry.
TextMetadata file_metadata(const std::map<std::string, std::string>& metadata) {
  TextMetadata out{{"Software", "pcphong " PCPHONG_VERSION}};
  for (const auto& [key, value] : metadata) out["pcphong:" + key] = value;
  return out;
}

// Writes through `write(temporary)` and renames the file into place; no file when it fails.
template <class Write>
void write_atomically(const std::string& path, Write write) {
  const std::string tmp = temporary_name(path);
  const std::string error = write(tmp);
  if (!error.empty()) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw ImageFileError(path + ": cannot write the file (" + error + ")");
  }
  publish(tmp, path);
}

}  // namespace

void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
                 const std::map<std::string, std::string>& metadata) {
  if (fs::path(path).extension() != ".png") throw ImageFileError(path + ": unsupported image format (use .png)");
  write_atomically(path, [&](const std::string& tmp) {
    return write_png_file(tmp, width, height, rgba.data(), file_metadata(metadata));
  });
}

void write_image(const std::string& path, const Image& image) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".exr") {
    std::vector<float> top_down(image.pixel_count() * 4);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 4; ++c)
          top_down[(std::size_t(y) * image.width + x) * 4 + c] = image.colour(image.index(x, image.height - 1 - y))[c];
    write_atomically(path, [&](const std::string& tmp) {
      return write_exr_file(tmp, image.width, image.height, top_down.data(), file_metadata(image.metadata));
    });
    return;
  }
  if (ext != ".png") throw ImageFileError(path + ": unsupported image format (use .png or .exr)");
  write_rgba8(path, image.width, image.height, to_rgba8_top_down(image), image.metadata);
}

std::vector<std::uint8_t> read_rgba8(const std::string& path, int& width, int& height) {
  std::vector<std::uint8_t> rgba;
  const std::string error = read_png_file(path, width, height, rgba);
  if (!error.empty()) throw ImageFileError(path + ": cannot read the image (" + error + ")");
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
