#include "cpu/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pcphong {
namespace {

std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
  std::int64_t q = n / d;
  if ((n % d != 0) && (n < 0)) --q;
  return q;
}

std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return -floor_div(-n, d); }  // d > 0

// The point where row yc meets the edge line p -> q, with its attributes.
SpanEnd on_edge(const WindowVertex& p, const WindowVertex& q, float yc, EdgeMode mode, const TwModel& model) {
  const float s = (yc - p.y) / (q.y - p.y);
  SpanEnd e;
  e.x = p.x + s * (q.x - p.x);
  e.z = p.z + s * (q.z - p.z);
  e.oow = p.oow + s * (q.oow - p.oow);
  float sw = s;
  if (mode == EdgeMode::Exact) {
    const float b = s * q.oow;
    sw = b / ((1.0f - s) * p.oow + b);  // paper eq. 4 along the edge
  } else if (mode == EdgeMode::Model) {
    // Along the edge the model sees a span from p (t_v = 0) to q (t_v = 1). Its colour
    // sensitivity is unknown here, so an adaptive model takes the exact step on edges.
    SpanParams sp{s, 1.0f, 1, p.oow, q.oow, std::numeric_limits<float>::infinity()};
    model.fill(sp, &sw);
  }
  e.normal = p.normal + sw * (q.normal - p.normal);
  e.position = p.position + sw * (q.position - p.position);
  return e;
}

}  // namespace

RowRange covered_rows(const SetupTriangle& t, int height) {
  const std::int64_t lo = std::min({t.p[0].y, t.p[1].y, t.p[2].y});
  const std::int64_t hi = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
  RowRange r;
  r.y0 = int(std::clamp<std::int64_t>(ceil_div(lo, 256), 0, height));
  r.y1 = int(std::clamp<std::int64_t>(floor_div(hi, 256) + 1, 0, height));
  return r;
}

PixelRange covered_range(const SetupTriangle& t, int y, int width) {
  std::int64_t lo = 0, hi = width - 1;  // inclusive pixel bounds
  const std::int64_t Y = std::int64_t(y) * 256;
  for (const Edge& e : t.e) {
    // Covered when a*256*px + k >= 0.
    const std::int64_t k = e.b * Y + e.c + e.bias;
    if (e.a > 0) lo = std::max(lo, ceil_div(-k, e.a * 256));
    else if (e.a < 0) hi = std::min(hi, floor_div(k, -e.a * 256));
    else if (k < 0) return {0, 0};
  }
  if (lo > hi) return {0, 0};
  return {int(lo), int(hi + 1)};
}

EdgeWalk make_edge_walk(const SetupTriangle& t) {
  WindowVertex v[3] = {t.v[0], t.v[1], t.v[2]};
  std::sort(v, v + 3, [](const WindowVertex& a, const WindowVertex& b) { return a.y < b.y; });
  EdgeWalk w;
  w.bottom = v[0];
  w.middle = v[1];
  w.top = v[2];
  w.degenerate = !(w.top.y > w.bottom.y);
  return w;
}

void span_ends(const EdgeWalk& w, float yc, EdgeMode mode, const TwModel& model, SpanEnd& a, SpanEnd& b) {
  // The long edge spans every row; the short one is bottom->middle below the middle vertex,
  // middle->top above it (or whichever of the two is not horizontal).
  a = on_edge(w.bottom, w.top, yc, mode, model);
  const bool lower = (yc < w.middle.y && w.middle.y > w.bottom.y) || !(w.top.y > w.middle.y);
  b = lower ? on_edge(w.bottom, w.middle, yc, mode, model) : on_edge(w.middle, w.top, yc, mode, model);
  if (b.x < a.x) std::swap(a, b);
}

SpanParams span_params(const SpanEnd& a, const SpanEnd& b, int x0, int x1) {
  SpanParams s;
  const float length = b.x - a.x;
  s.offset0 = (float(x0) + 0.5f) - a.x;
  s.inv_length = length > 0.0f ? 1.0f / length : 0.0f;
  s.count = x1 - x0;
  s.oow_a = a.oow;
  s.oow_b = b.oow;
  return s;
}

}  // namespace pcphong
