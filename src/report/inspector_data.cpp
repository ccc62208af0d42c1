#include "report/inspector_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include "compare/compare.h"
#include "io/image_io.h"

namespace pcphong {
namespace {

std::string base64(const std::vector<std::uint8_t>& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t(in[i]) << 16) | (i + 1 < in.size() ? std::uint32_t(in[i + 1]) << 8 : 0) |
                            (i + 2 < in.size() ? std::uint32_t(in[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? table[n & 63] : '=';
  }
  return out;
}

std::vector<std::uint8_t> deflate(const std::vector<std::uint8_t>& in) {
  uLongf size = compressBound(uLong(in.size()));
  std::vector<std::uint8_t> out(size);
  if (compress2(out.data(), &size, in.data(), uLong(in.size()), 6) != Z_OK)
    throw std::runtime_error("zlib could not compress the inspector data");
  out.resize(size);
  return out;
}

}  // namespace

void write_inspector_data(const std::string& path, const std::string& case_name, const Image& mesa, const Image& cpu) {
  const std::vector<std::uint8_t> a = to_rgba8_top_down(mesa), b = to_rgba8_top_down(cpu);
  const std::size_t n = mesa.pixel_count();
  std::vector<std::uint8_t> planes(a);
  planes.insert(planes.end(), b.begin(), b.end());
  planes.resize(n * 11);
  std::uint8_t* bound = planes.data() + n * 8;
  std::uint8_t* why = planes.data() + n * 10;
  for (std::size_t p = 0; p < n; ++p) {
    const int x = int(p % std::size_t(mesa.width)), y = mesa.height - 1 - int(p / std::size_t(mesa.width));
    const std::size_t gl = mesa.index(x, y);
    const float lsb = cpu.error_bound_lsb.empty() ? 0.0f : cpu.error_bound_lsb[gl];
    const auto q = std::uint16_t(std::min(65535.0, std::ceil(double(lsb) * 100.0)));
    bound[2 * p] = std::uint8_t(q & 0xff);
    bound[2 * p + 1] = std::uint8_t(q >> 8);
    int error = 0;
    for (int c = 0; c < 3; ++c) error = std::max(error, std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c])));
    why[p] = std::uint8_t(classify_pixel(mesa, cpu, gl, error));
  }
  const nlohmann::json head = {{"width", mesa.width}, {"height", mesa.height}};
  write_text_file(path, "window.PCPHONG_PIXELS = window.PCPHONG_PIXELS || {};\nwindow.PCPHONG_PIXELS[" +
                            nlohmann::json(case_name).dump() + "] = Object.assign(" + head.dump() + ", {data: \"" +
                            base64(deflate(planes)) + "\"});\n");
}

}  // namespace pcphong
