#include "cpu/setup.h"

#include <cmath>
#include <utility>

namespace pcphong {

template <class T>
WindowVertexT<T> to_window(const ClipVertexT<T>& v, const ViewportRect& vp) {
  WindowVertexT<T> w;
  w.oow = T(1) / v.clip.w;
  const T sx = T(0.5) * T(vp.width), sy = T(0.5) * T(vp.height), sz = T(0.5);
  const T tx = T(vp.x) + sx, ty = T(vp.y) + sy, tz = T(0.5);
  const T nx = v.clip.x * w.oow, ny = v.clip.y * w.oow, nz = v.clip.z * w.oow;
  if (v.made_by_clipper) {
    w.x = nx * sx + tx;
    w.y = ny * sy + ty;
    w.z = nz * sz + tz;
  } else {
    w.x = std::fma(nx, sx, tx);
    w.y = std::fma(ny, sy, ty);
    w.z = std::fma(nz, sz, tz);
  }
  w.normal = v.normal;
  w.position = v.position;
  return w;
}

template <class T>
FixedPoint snap(T x, T y) {
  // llrint rounds half to even in the default rounding mode, as llvmpipe's util_iround does.
  return {std::llrint((x - T(0.5)) * T(256)), std::llrint((y - T(0.5)) * T(256))};
}

Edge make_edge(FixedPoint from, FixedPoint to) {
  const std::int64_t dx = to.x - from.x, dy = to.y - from.y;
  Edge e;
  // E(X, Y) = dx (Y - from.y) - dy (X - from.x): positive on the left of from -> to.
  e.a = -dy;
  e.b = dx;
  e.c = dy * from.x - dx * from.y;
  // The inward normal of a counter-clockwise edge is its left normal (-dy, dx).
  const bool covered_on_edge = (-dy > 0) || (dy == 0 && dx > 0);
  e.bias = covered_on_edge ? 0 : -1;
  return e;
}

template <class T>
bool setup_triangle(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, bool mirrored,
                    CullMode cull, SetupTriangleT<T>& out) {
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  // After clipping every window position lies within the viewport (at most 16384 px) up to
  // rounding; one that is not finite or beyond 2^22 px can only come from clip arithmetic that
  // overflowed, and it would overflow the 64-bit edge functions below (found by the fuzzer).
  // Such a triangle is discarded, as llvmpipe discards one with a NaN or Inf clip distance.
  constexpr T kLimit = T(1 << 22);
  for (const WindowVertexT<T>* v : {&a, &b, &c})
    if (!(std::abs(v->x) < kLimit && std::abs(v->y) < kLimit)) return false;
  for (int i = 0; i < 3; ++i) out.p[i] = snap(out.v[i].x, out.v[i].y);
  const std::int64_t area = (out.p[1].x - out.p[0].x) * (out.p[2].y - out.p[0].y) -
                            (out.p[2].x - out.p[0].x) * (out.p[1].y - out.p[0].y);
  if (area == 0) return false;  // zero snapped area: dropped (MESA.md)
  const bool ccw = area > 0;
  out.front_facing = ccw != mirrored;  // glFrontFace(GL_CCW), or GL_CW for a mirrored instance
  if (cull == CullMode::Back && !out.front_facing) return false;
  if (!ccw) {
    std::swap(out.v[1], out.v[2]);
    std::swap(out.p[1], out.p[2]);
  }
  for (int i = 0; i < 3; ++i) out.e[i] = make_edge(out.p[i], out.p[(i + 1) % 3]);
  return true;
}

template WindowVertexT<float> to_window(const ClipVertexT<float>&, const ViewportRect&);
template WindowVertexT<double> to_window(const ClipVertexT<double>&, const ViewportRect&);
template FixedPoint snap(float, float);
template FixedPoint snap(double, double);
template bool setup_triangle(const WindowVertexT<float>&, const WindowVertexT<float>&, const WindowVertexT<float>&, bool,
                             CullMode, SetupTriangleT<float>&);
template bool setup_triangle(const WindowVertexT<double>&, const WindowVertexT<double>&, const WindowVertexT<double>&,
                             bool, CullMode, SetupTriangleT<double>&);

}  // namespace pcphong
