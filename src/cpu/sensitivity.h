// How much a span's colour can change per unit of t_w error: the link between a model's t_w
// bound (cpu/models/error_bounds.h) and an error in 8-bit LSB, used by the adaptive model and by
// the conformance checks of every model's bound.
#pragma once
#include <vector>

#include "core/lighting.h"
#include "cpu/raster.h"
#include "cpu/setup.h"

namespace pcphong {

// An upper bound S, in LSB per unit of t_w error, such that moving t_w by delta anywhere on the
// span between ends a and b changes no channel of the Phong colour (core/lighting.h) by more than
// S delta (to first order in delta). Derivation, with theta the angle a unit vector turns:
//   normal:   theta_n <= (pi/2) delta |N_b - N_a| / min_t |N(t)|
//   view:     theta_v <= (pi/2) delta |P_b - P_a| / min_t |P(t)|            (0 if orthographic)
//   light j:  theta_l <= (pi/2) delta |P_b - P_a| / d_j,  d_j = min_t |L_j - P(t)|  (0 if directional)
//   N.L moves by <= theta_n + theta_l; R = 2(N.L)N - L by <= 4 theta_n + 3 theta_l; R.V by
//   <= 4 theta_n + 3 theta_l + theta_v; (R.V)^s by <= s times that (s >= 1, R.V <= 1);
//   attenuation 1/d^2 by a relative 2 delta |dP| / d_j, the range window by <= 8 delta |dP| / range,
//   the spot factor by <= 2 theta_l / (cos_inner - cos_outer).
//   S = 255 sum_j A_j c_j [k_d (theta_n + theta_l) + k_s s (4 theta_n + 3 theta_l + theta_v)
//                          + (k_d + k_s) dA_j / A_j] / delta
// with A_j the largest attenuation on the span and c_j, k_d, k_s the largest channels. Not
// covered: the jump of the specular term where N.L crosses 0 (Phong's own discontinuity).
float colour_sensitivity(const SpanEnd& a, const SpanEnd& b, const PhongMaterial& m,
                         const std::vector<EyeLight>& lights, bool orthographic);

// The same bound for every span of a triangle at once, from its vertices: a span's ends and pixels
// lie in the triangle, so with c the vertices' centroid and r their largest distance from it,
// |N| >= |N_c| - r_N, |N_b - N_a| <= 2 r_N, and so for positions and light distances. Looser than a
// span's own, and a few hundred times cheaper per span on small triangles (adaptive's short spans).
float triangle_sensitivity(const WindowVertex (&v)[3], const PhongMaterial& m, const std::vector<EyeLight>& lights,
                           bool orthographic);

// The distance from point q to the segment [a, b].
float distance_to_segment(const glm::vec3& q, const glm::vec3& a, const glm::vec3& b);

}  // namespace pcphong
