// Stage 6, shade, across pixels: the same per-pixel computation as shade.cpp, a vector of pixels at
// a time (Google Highway, chosen when the program starts: AVX2 or AVX-512, both with fused
// multiply-adds). It must equal the scalar code bit for bit (tests/test_wide.cpp); shade.cpp is the
// specification. The only file that includes Highway is shade_wide.cpp.
#pragma once
#include <string>
#include <vector>

#include "cpu/shade.h"

namespace pcphong {

// Shades the span as shade_span<float> would and returns true, or returns false when no wide
// kernel runs (no suitable target on this CPU, or the scalar code was asked for). Depth, coverage,
// bounds and ids are written at once; a colour may wait until a vector of pixels is full, at the
// latest until shade_flush_wide, which must follow the last span of a band of rows (before other
// code reads the frame or another thread draws those rows).
bool shade_span_wide(const ShadeContext& ctx, const SetupTriangle& t, const SpanEnd& a, const SpanEnd& b,
                     const SpanPixels<float>& span, const float* tw, int x0, int y, float bound_lsb, Image& frame);

// Lights and writes the pixels this thread's wide kernel still holds (none on the scalar path).
void shade_flush_wide(Image& frame);

// The wide targets this build has and this CPU runs, best first ("avx3", "avx2"); "scalar" is
// always possible.
std::vector<std::string> available_simd_targets();
// Chooses the target: "auto" (the best available, the default), "scalar", or one of
// available_simd_targets(). Throws std::invalid_argument for another name. The environment
// variable PCPHONG_SIMD sets the default.
void set_simd_target(const std::string& name);
// The target in use: "avx3", "avx2" or "scalar".
std::string simd_target();

}  // namespace pcphong
