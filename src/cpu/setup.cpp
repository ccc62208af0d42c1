#include "cpu/setup.h"

#include <cmath>
#include <utility>

namespace pcphong {

WindowVertex to_window(const ClipVertex& v, int width, int height) {
  WindowVertex w;
  w.oow = 1.0f / v.clip.w;
  const float sx = 0.5f * float(width), sy = 0.5f * float(height), sz = 0.5f;
  const float tx = 0.0f + sx, ty = 0.0f + sy, tz = 0.5f;
  const float nx = v.clip.x * w.oow, ny = v.clip.y * w.oow, nz = v.clip.z * w.oow;
  if (v.made_by_clipper) {
    w.x = nx * sx + tx;
    w.y = ny * sy + ty;
    w.z = nz * sz + tz;
  } else {
    w.x = std::fmaf(nx, sx, tx);
    w.y = std::fmaf(ny, sy, ty);
    w.z = std::fmaf(nz, sz, tz);
  }
  w.normal = v.normal;
  w.position = v.position;
  return w;
}

FixedPoint snap(float x, float y) {
  // lrintf rounds half to even in the default rounding mode, as llvmpipe's util_iround does.
  return {std::lrintf((x - 0.5f) * 256.0f), std::lrintf((y - 0.5f) * 256.0f)};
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

bool setup_triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, bool mirrored, CullMode cull,
                    SetupTriangle& out) {
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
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

}  // namespace pcphong
