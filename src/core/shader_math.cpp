// gallivm's transcendental approximations (src/gallium/auxiliary/gallivm/lp_bld_arit.c, Mesa
// 22.3), operation by operation. The coefficients are those tables, rounded to float as
// lp_build_const_vec rounds them.
#include "core/shader_math.h"

#include <bit>
#include <cfloat>
#include <cstdint>
#include <limits>

namespace pcphong {
namespace {

constexpr const auto& kLog2Poly = kLlvmpipeLog2Poly;
constexpr const auto& kExp2Poly = kLlvmpipeExp2Poly;

// lp_build_polynomial: even and odd coefficients evaluated separately in x^2, each step
// fma(x2, acc, c_i), joined as fma(odd, x, even).
template <int N>
inline float polynomial(float x, const float (&c)[N]) {
  const float x2 = x * x;
  float even = 0.0f, odd = 0.0f;
  bool has_even = false, has_odd = false;
  for (int i = N - 1; i >= 0; --i) {
    float& acc = (i % 2 == 0) ? even : odd;
    bool& has = (i % 2 == 0) ? has_even : has_odd;
    acc = has ? std::fma(x2, acc, c[i]) : c[i];
    has = true;
  }
  return has_odd ? std::fma(odd, x, even) : even;
}

// The bodies, inline so that each clone of llvmpipe_pow compiles them with its own instructions.
inline float log2_safe(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const float exponent = float(int((bits & 0x7f800000u) >> 23) - 127);
  const float mantissa = std::bit_cast<float>((bits & 0x007fffffu) | std::bit_cast<std::uint32_t>(1.0f));
  const float y = (mantissa - 1.0f) / (mantissa + 1.0f);
  const float z = y * y;
  float result = std::fma(y, polynomial(z, kLog2Poly), exponent);
  if (x >= std::numeric_limits<float>::infinity()) result = std::numeric_limits<float>::infinity();
  if (x == 0.0f) result = -std::numeric_limits<float>::infinity();
  if (x < 0.0f) result = std::numeric_limits<float>::quiet_NaN();
  return result;
}

inline float exp2_approx(float x) {
  if (x != x) return x;  // NaN stays NaN
  x = std::fmax(std::fmin(x, 128.0f), -126.99999f);
  const float floor_x = std::floor(x);
  const float fraction = x - floor_x;
  const std::int32_t ipart = std::int32_t(floor_x);
  const float scale = std::bit_cast<float>(std::uint32_t(ipart + 127) << 23);
  return scale * polynomial(fraction, kExp2Poly);
}

}  // namespace

float llvmpipe_log2(float x) { return log2_safe(x); }
float llvmpipe_exp2(float x) { return exp2_approx(x); }

// Compiled twice, with and without FMA instructions, chosen when the program starts: std::fma is
// exact either way, but a libm call per step costs more than the rest of a pixel.
__attribute__((target_clones("fma", "default"))) float llvmpipe_pow(float x, float y) {
  const bool zero = std::fabs(x) < FLT_MIN;  // == 0 under denormals-are-zero
  if (zero) return 0.0f;
  return exp2_approx(log2_safe(x) * y);
}

}  // namespace pcphong
