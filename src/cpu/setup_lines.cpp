// Stage 3 for lines and points: llvmpipe's rules for GL_LINES of width 1 and GL_POINTS of size 1
// (lp_setup_line.c, lp_setup_point.c; Mesa 22.3, confirmed on pixels: docs/points-and-lines.md).
// Each primitive becomes the quad llvmpipe rasterizes, as two records (setup_quad), whose planes
// are then replaced by the primitive's own: the raster and shade stages draw them as they draw
// triangles.
#include <cmath>

#include "cpu/clip.h"
#include "cpu/draw.h"
#include "cpu/vertex_lighting.h"

namespace pcphong {
namespace {

// The two ends of a line, or a point, after clipping: window position and varyings.
template <class T>
struct End {
  WindowVertexT<T> w;
  InputVaryingsT<T> in{};
};

// lp_setup_line.c's plane terms. A line's attributes vary along its major axis only ("the preferred
// wide-lines formula"): for an x-major line dx' = dx (1 + (dy/dx)^2) and dy' = 0, so that
// dadx = (a1 - a2) dx' / (dx^2 + dy^2), which is (a1 - a2) / dx but for rounding; y-major likewise.
template <class T>
struct LineBasis {
  T dx, dy, oneoverarea, x1_centre, y1_centre;
};

// linear_coef / perspective_coef: every step rounded, left to right, as the C source is written.
template <class T>
PlaneT<T> line_plane(const LineBasis<T>& b, T a1, T a2) {
  const T da21 = a1 - a2;
  PlaneT<T> p;
  p.dadx = da21 * b.dx * b.oneoverarea;
  p.dady = da21 * b.dy * b.oneoverarea;
  p.a0 = a1 - (p.dadx * b.x1_centre + p.dady * b.y1_centre);
  return p;
}

// util_iround(FIXED_ONE * a), of a position already minus the half-pixel offset. On x86-64 util_iround
// is (int)(f + 0.5f) (f - 0.5f below 0): halves round away from zero, after a rounded addition,
// where a triangle's vertices are snapped with cvtps (half to even, MESA.md). Measured: with half to
// even, 1 point in 3,000 was drawn one pixel over.
template <class T>
std::int64_t subpixel_snap(T a) {
  const T f = a * T(256);
  return f >= T(0) ? std::int64_t(f + T(0.5)) : std::int64_t(f - T(0.5));
}

template <class T>
T frac(T f) {
  return f - std::floor(f);
}

// Whether the line's start and end pixels are drawn under the diamond-exit rule (GL 4.6 core spec.
// 14.5.1), as lp_setup_line.c decides it; `diff` is each end's offset from its pixel centre. The
// x-major and y-major tests are written out as the source writes them: they are not mirror images
// where an offset is 0 (sign(-0) is sign(0)), nor at the y-major end's intersection test (>= 0).
struct DiamondExit {
  bool draw_start, draw_end;
};

template <class T>
bool sign(T x) {
  return x >= T(0);
}

template <class T>
DiamondExit diamond_exit_x_major(T x1diff, T y1diff, T x2diff, T y2diff, T dx, T dy, T frac_y1, T frac_y2) {
  const T dydx = dy / dx;
  DiamondExit d;
  if (std::abs(x1diff) + std::abs(y1diff) < T(0.5)) d.draw_start = true;
  else if (sign(x1diff) == sign(-dx)) d.draw_start = false;
  else if (sign(-y1diff) != sign(dy)) d.draw_start = true;
  else {
    const T yintersect = frac_y1 + x1diff * dydx;
    d.draw_start = yintersect < T(1) && yintersect > T(0);
  }
  if (std::abs(x2diff) + std::abs(y2diff) < T(0.5)) d.draw_end = false;
  else if (sign(x2diff) != sign(-dx)) d.draw_end = false;
  else if (sign(-y2diff) == sign(dy)) d.draw_end = true;
  else {
    const T yintersect = frac_y2 + x2diff * dydx;
    d.draw_end = yintersect < T(1) && yintersect > T(0);
  }
  return d;
}

template <class T>
DiamondExit diamond_exit_y_major(T x1diff, T y1diff, T x2diff, T y2diff, T dx, T dy, T frac_x1, T frac_x2) {
  const T dxdy = dx / dy;
  DiamondExit d;
  if (std::abs(x1diff) + std::abs(y1diff) < T(0.5)) d.draw_start = true;
  else if (sign(-y1diff) == sign(dy)) d.draw_start = false;
  else if (sign(x1diff) != sign(-dx)) d.draw_start = true;
  else {
    const T xintersect = frac_x1 + y1diff * dxdy;
    d.draw_start = xintersect < T(1) && xintersect > T(0);
  }
  if (std::abs(x2diff) + std::abs(y2diff) < T(0.5)) d.draw_end = false;
  else if (sign(-y2diff) != sign(dy)) d.draw_end = false;
  else if (sign(x2diff) == sign(-dx)) d.draw_end = true;
  else {
    const T xintersect = frac_x2 + y2diff * dxdy;
    d.draw_end = xintersect < T(1) && xintersect >= T(0);
  }
  return d;
}

// The line's quad corners in fixed point (snap()'s units), as lp_setup_line.c places them for a
// line that is not rectangular (no multisampling, no smoothing) of width 1; false for a line of
// zero length. The quad runs from end to end, 1 pixel wide across the minor axis; an end whose
// pixel the diamond-exit rule draws but the quad would not ("will draw" differs), or the reverse,
// is moved half a pixel along the line.
//
// Where an end lies exactly on a pixel centre's column (x-major) or row (y-major), its offset
// from the centre is 0 and the source's "will draw" comparison decides. llvmpipe 22.3 is matched
// on every pixel (8 random scenes of 4,000 lines with a third of their ends on the quarter-pixel
// grid, tests/test_lines.cpp) only with these comparisons, four of which are the opposite of the
// source's at 0 (marked *; lp_setup_line.c's FIXME says these tests are made in float, not as the
// planes decide; why they differ we did not find):
//   x-major, dx < 0: start x1diff <= 0, end x2diff >= 0 *;  dx >= 0: start x1diff > 0, end x2diff <= 0
//   y-major, dy > 0: start y1diff >= 0 *, end y2diff <= 0;  dy <= 0: start y1diff < 0 *, end y2diff >= 0 *
template <class T>
bool line_quad(const WindowVertexT<T>& v1_in, const WindowVertexT<T>& v2_in, FixedPoint (&p)[4], LineBasis<T>& basis) {
  const T dx = v1_in.x - v2_in.x, dy = v1_in.y - v2_in.y;
  const T area = dx * dx + dy * dy;
  if (area == T(0)) return false;
  basis = {dx, dy, T(1) / area, v1_in.x - T(0.5), v1_in.y - T(0.5)};
  T x1diff = v1_in.x - std::floor(v1_in.x) - T(0.5), y1diff = v1_in.y - std::floor(v1_in.y) - T(0.5);
  T x2diff = v2_in.x - std::floor(v2_in.x) - T(0.5), y2diff = v2_in.y - std::floor(v2_in.y) - T(0.5);
  constexpr std::int64_t kHalfWidth = 128;  // util_iround(1.0) * FIXED_ONE / 2
  const WindowVertexT<T>* v1 = &v1_in;
  const WindowVertexT<T>* v2 = &v2_in;
  T x_offset = 0, y_offset = 0, x_offset_end = 0, y_offset_end = 0;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  if (x_major) {
    const T dydx = dy / dx;
    if (y2diff == T(-0.5) && dy < T(0)) y2diff = T(0.5);
    const auto [draw_start, draw_end] = diamond_exit_x_major(x1diff, y1diff, x2diff, y2diff, dx, dy, frac(v1_in.y), frac(v2_in.y));
    basis.dx = dx * (T(1) + dydx * dydx);
    basis.dy = T(0);
    if (dx < T(0)) {
      std::swap(v1, v2);
      if ((x1diff <= T(0)) != draw_start) x_offset_end = -x1diff - T(0.5), y_offset_end = x_offset_end * dydx;
      if ((x2diff >= T(0)) != draw_end) x_offset = -x2diff - T(0.5), y_offset = x_offset * dydx;
    } else {
      if ((x1diff > T(0)) != draw_start) x_offset = -x1diff + T(0.5), y_offset = x_offset * dydx;
      if ((x2diff <= T(0)) != draw_end) x_offset_end = -x2diff + T(0.5), y_offset_end = x_offset_end * dydx;
    }
  } else {
    const T dxdy = dx / dy;
    if (x2diff == T(-0.5) && dx < T(0)) x2diff = T(0.5);
    const auto [draw_start, draw_end] = diamond_exit_y_major(x1diff, y1diff, x2diff, y2diff, dx, dy, frac(v1_in.x), frac(v2_in.x));
    basis.dx = T(0);
    basis.dy = dy * (T(1) + dxdy * dxdy);
    if (dy > T(0)) {
      std::swap(v1, v2);
      if ((y1diff >= T(0)) != draw_start) y_offset_end = -y1diff + T(0.5), x_offset_end = y_offset_end * dxdy;
      if ((y2diff <= T(0)) != draw_end) y_offset = -y2diff + T(0.5), x_offset = y_offset * dxdy;
    } else {
      if ((y1diff < T(0)) != draw_start) y_offset = -y1diff - T(0.5), x_offset = y_offset * dxdy;
      if ((y2diff >= T(0)) != draw_end) y_offset_end = -y2diff - T(0.5), x_offset_end = y_offset_end * dxdy;
    }
  }
  const std::int64_t x1 = subpixel_snap(v1->x + x_offset - T(0.5)), x2 = subpixel_snap(v2->x + x_offset_end - T(0.5));
  const std::int64_t y1 = subpixel_snap(v1->y + y_offset - T(0.5)), y2 = subpixel_snap(v2->y + y_offset_end - T(0.5));
  const std::int64_t wx = x_major ? 0 : kHalfWidth, wy = x_major ? kHalfWidth : 0;
  p[0] = {x1 - wx, y1 - wy};
  p[1] = {x2 - wx, y2 - wy};
  p[2] = {x2 + wx, y2 + wy};
  p[3] = {x1 + wx, y1 + wy};
  return true;
}

// The value at window position (x, y) of the line from a to b, for the span models, which read a
// record's corners: screen-linear depth and 1/w, the varyings over w unless `linear` (GLSL
// noperspective), all along the major axis as the line's planes are.
template <class T>
End<T> along(const End<T>& a, const End<T>& b, T x, T y, bool x_major, bool linear) {
  const T s = x_major ? (x - a.w.x) / (b.w.x - a.w.x) : (y - a.w.y) / (b.w.y - a.w.y);
  End<T> c = a;
  c.w.x = x, c.w.y = y;
  c.w.z = a.w.z + s * (b.w.z - a.w.z);
  c.w.oow = a.w.oow + s * (b.w.oow - a.w.oow);
  auto value = [&](T va, T vb) {
    if (linear) return va + s * (vb - va);
    return (va * a.w.oow + s * (vb * b.w.oow - va * a.w.oow)) / c.w.oow;
  };
  for (int k = 0; k < 3; ++k) {
    c.w.normal[k] = value(a.w.normal[k], b.w.normal[k]);
    c.w.position[k] = value(a.w.position[k], b.w.position[k]);
  }
  for (int k = 0; k < kInputVaryings; ++k) c.in.v[k] = value(a.in.v[k], b.in.v[k]);
  return c;
}

template <class T>
T varying_of(const WindowVertexT<T>& w, int k) {
  return k < 3 ? w.normal[k] : w.position[k - 3];
}

// What both primitives' set-up shares: the records of the quad, then each one's planes replaced.
template <class T>
struct QuadJob {
  const RowShare& share;
  VaryingPlanes varyings, input_planes;
  std::vector<SetupTriangleT<T>>& out;
  std::vector<TriangleInputsT<T>>* inputs;  // null: the draw has no material inputs
  int instance;
};

template <class T, class PlaneOf>
void record_quad(const QuadJob<T>& job, const FixedPoint (&p)[4], const End<T> (&corner)[4], std::uint32_t primitive,
                 PlaneOf plane_of) {
  WindowVertexT<T> w[4];
  InputVaryingsT<T> in[4];
  for (int i = 0; i < 4; ++i) w[i] = corner[i].w, in[i] = corner[i].in;
  const int n = setup_quad(p, w, in, job.varyings, job.input_planes, job.share, job.out, job.inputs);
  for (int r = 0; r < n; ++r) {
    SetupTriangleT<T>& t = job.out[job.out.size() - std::size_t(n - r)];
    t.instance = job.instance;
    t.primitive = primitive;
    // plane_of(value at the first end, at the second, over w): the primitive's plane.
    t.z = plane_of([](const End<T>& e) { return e.w.z; }, false);
    t.oow = plane_of([](const End<T>& e) { return e.w.oow; }, false);
    if (job.varyings != VaryingPlanes::None)
      for (int k = 0; k < 6; ++k)
        t.varying[k] = plane_of([k](const End<T>& e) { return varying_of(e.w, k); }, job.varyings == VaryingPlanes::Perspective);
    if (job.inputs)
      for (int k = 0; k < kInputVaryings; ++k)
        (*job.inputs)[t.inputs].plane[k] = plane_of([k](const End<T>& e) { return e.in.v[k]; }, job.input_planes == VaryingPlanes::Perspective);
  }
}

// As snap_triangle: a window position beyond 2^22 px (or not finite) can only come from clip
// arithmetic that overflowed; such a primitive is dropped, as llvmpipe drops one with a NaN or Inf
// clip distance, before its snapping could overflow.
template <class T>
bool in_range(const WindowVertexT<T>& w) {
  constexpr T kLimit = T(1 << 22);
  return std::abs(w.x) < kLimit && std::abs(w.y) < kLimit;
}

template <class T>
void setup_line(const QuadJob<T>& job, const End<T>& a, const End<T>& b, bool linear, std::uint32_t primitive) {
  if (!in_range(a.w) || !in_range(b.w)) return;
  FixedPoint p[4];
  LineBasis<T> basis;
  if (!line_quad(a.w, b.w, p, basis)) return;
  const bool x_major = std::abs(a.w.x - b.w.x) >= std::abs(a.w.y - b.w.y);
  End<T> corner[4];
  for (int i = 0; i < 4; ++i)
    corner[i] = along(a, b, T(p[i].x) / T(256) + T(0.5), T(p[i].y) / T(256) + T(0.5), x_major, linear);
  record_quad(job, p, corner, primitive, [&](auto value, bool over_w) {
    const T v1 = value(a), v2 = value(b);
    return over_w ? line_plane(basis, v1 * a.w.oow, v2 * b.w.oow) : line_plane(basis, v1, v2);
  });
}

// lp_setup_point.c, points rasterized as quads (a core profile's point sprites): the square of
// side 1 around the point, x0 = snap(x - 0.5) - 128 and y0 likewise, covers the centres with
// x0 <= X < x0 + 256 and y0 <= Y < y0 + 256 (the left and bottom edges in, as a triangle's). Every
// attribute is constant: a0 = a / w for a varying over w, which the shader divides by the
// constant 1/w.
template <class T>
void setup_point(const QuadJob<T>& job, const End<T>& a, std::uint32_t primitive) {
  if (!in_range(a.w)) return;
  const std::int64_t x0 = subpixel_snap(a.w.x - T(0.5)) - 128, y0 = subpixel_snap(a.w.y - T(0.5)) - 128;
  const FixedPoint p[4] = {{x0, y0}, {x0 + 256, y0}, {x0 + 256, y0 + 256}, {x0, y0 + 256}};
  End<T> corner[4];
  for (int i = 0; i < 4; ++i) {
    corner[i] = a;
    corner[i].w.x = T(p[i].x) / T(256) + T(0.5), corner[i].w.y = T(p[i].y) / T(256) + T(0.5);
  }
  record_quad(job, p, corner, primitive, [&](auto value, bool over_w) {
    return PlaneT<T>{over_w ? value(a) * a.w.oow : value(a), T(0), T(0)};
  });
}

}  // namespace

template <class T>
void setup_lines_and_points(const DrawList& list, const InstanceVertices<T>& v, std::size_t begin, std::size_t end,
                            ClipAttributes clip_mode, VaryingPlanes varyings, const RowShare& share,
                            std::vector<SetupTriangleT<T>>& out, std::vector<TriangleInputsT<T>>* inputs) {
  const DrawItem& item = list.items[std::size_t(v.instance)];
  const MeshArrays& mesh = item.mesh;
  const bool with_inputs = inputs && item.inputs;
  const bool linear = clip_mode == ClipAttributes::NoPerspective;
  const QuadJob<T> job{share, varyings, linear ? VaryingPlanes::Linear : VaryingPlanes::Perspective, out,
                       with_inputs ? inputs : nullptr, v.instance};
  // An end as set-up receives it: the vertex loop's window position where the vertex is inside,
  // else the clipper's (for a line) after the viewport transform.
  auto vertex_end = [&](std::uint32_t i) {
    End<T> e;
    e.w = v.window[i];
    if (with_inputs) e.in = vertex_inputs(list, v, i);
    return e;
  };
  auto clipped_end = [&](const ClipVertexT<T>& c) {
    End<T> e;
    to_window(c, list.view.viewport, e.w);
    e.in = c.inputs;
    return e;
  };
  for (std::size_t prim = begin; prim < end; ++prim) {
    if (mesh.topology == Topology::Points) {
      const std::uint32_t i = mesh.indices[prim];
      if (v.inside[i]) setup_point(job, vertex_end(i), std::uint32_t(prim));
      continue;
    }
    const std::uint32_t i0 = mesh.indices[2 * prim], i1 = mesh.indices[2 * prim + 1];
    if (v.inside[i0] & v.inside[i1]) {
      setup_line(job, vertex_end(i0), vertex_end(i1), linear, std::uint32_t(prim));
      continue;
    }
    ClipVertexT<T> a, b;
    if (clip_line(clip_vertex(list, v, i0, with_inputs), clip_vertex(list, v, i1, with_inputs), clip_mode, a, b))
      setup_line(job, clipped_end(a), clipped_end(b), linear, std::uint32_t(prim));
  }
}

template void setup_lines_and_points(const DrawList&, const InstanceVertices<float>&, std::size_t, std::size_t,
                                     ClipAttributes, VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<float>>&,
                                     std::vector<TriangleInputsT<float>>*);
template void setup_lines_and_points(const DrawList&, const InstanceVertices<double>&, std::size_t, std::size_t,
                                     ClipAttributes, VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<double>>&,
                                     std::vector<TriangleInputsT<double>>*);

}  // namespace pcphong
