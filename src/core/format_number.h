// A number as printf formats it, for the tables and plots the tool writes (SVG, Markdown).
#pragma once
#include <cstdio>
#include <string>

namespace pcphong {

inline std::string format_number(const char* printf_format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, printf_format, v);
  return b;
}

}  // namespace pcphong
