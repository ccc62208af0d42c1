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

// gallivm's polynomial coefficients (lp_bld_arit.c), rounded to float as lp_build_const_vec rounds
// them. LOG_POLY_DEGREE 4: minimax fit of log2((1 + sqrt(x)) / (1 - sqrt(x))) / sqrt(x) on
// [0, 1/9). EXP_POLY_DEGREE 5: minimax fit of 2^x on [0, 1), coefficient 0 set to 1.0 in the source.
// The wide shade kernel (cpu/shade_wide.cpp) evaluates the same tables.
inline constexpr float kLlvmpipeLog2Poly[5] = {float(2.88539009343309178325), float(0.961791550404184197881),
                                               float(0.577440339438736392009), float(0.403343858251329912514),
                                               float(0.406718052498846252698)};
inline constexpr float kLlvmpipeExp2Poly[6] = {1.0f, float(0.693153073200168932794), float(0.240153617044375388211),
                                               float(0.0558263180532956664775), float(0.00898934009049466391101),
                                               float(0.00187757667519147912699)};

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
