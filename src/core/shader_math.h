// The fragment shader's arithmetic as llvmpipe computes it (Mesa 22.3, MESA.md "llvmpipe's
// fragment arithmetic, bit for bit"), so that the CPU's lighting can equal phong.frag to the bit.
//  - GLSL a*b + c is never fused (NIR lower_ffma32): written here as separate rounded steps;
//    the project builds with -ffp-contract=off, so the compiler cannot fuse them either.
//  - dot() is scalarised from the last component: (z*z' + y*y') + x*x' (NIR lower_fdot).
//  - normalize(v) = v * (1 / sqrt(dot(v, v))); sqrt and division are exact IEEE.
//  - pow(x, y) = exp2(log2(x) * y) with gallivm's polynomials, every polynomial step a fused
//    multiply-add (lp_build_mad is llvm.fmuladd, an FMA on this CPU); 0 where x == 0.
// For T = double (the CPU's reference path) the same names are the plain library functions.
#pragma once
#include <cmath>
#include <type_traits>

#include <glm/glm.hpp>

namespace pcphong {

template <class T>
T shader_dot(const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
  return (a.z * b.z + a.y * b.y) + a.x * b.x;
}

template <class T>
glm::vec<3, T> shader_normalize(const glm::vec<3, T>& v) {
  return v * (T(1) / std::sqrt(shader_dot(v, v)));
}

// gallivm's lp_build_log2_safe: exponent from the bits, mantissa m in [1, 2),
// y = (m - 1) / (m + 1), log2 = fma(y, P(y^2), exponent) with P of degree 4 (5 coefficients,
// lp_build_log2_polynomial); x < 0 gives NaN, x == 0 -inf, x == inf inf.
float llvmpipe_log2(float x);
// gallivm's lp_build_exp2: x clamped to [-126.99999, 128] (NaN kept), 2^floor(x) from the bits
// times the degree-5 lp_build_exp2_polynomial of the fraction (coefficient 0 exactly 1).
float llvmpipe_exp2(float x);
// lp_build_pow: exp2(log2_safe(x) * y), then 0 where x == 0. Denormal x counts as 0, as the
// rasterizer threads run with denormals-are-zero.
float llvmpipe_pow(float x, float y);

template <class T>
T shader_pow(T x, T y) {
  if constexpr (std::is_same_v<T, float>) return llvmpipe_pow(x, y);
  else return std::pow(x, y);
}

}  // namespace pcphong
