#include "cpu/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace pcphong {
namespace {

// The edge parameter s_w that is perspective-correct for screen parameter s (paper eq. 4 along
// the edge), or what the model makes of it.
template <class T>
T edge_tw(T s, T oow_p, T oow_q, EdgeMode mode, const TwModel& model) {
  if (mode == EdgeMode::ScreenLinear) return s;
  if (mode == EdgeMode::Model) {
    if constexpr (std::is_same_v<T, float>) {
      // Along the edge the model sees a span from p (t_v = 0) to q (t_v = 1). Its colour
      // sensitivity is unknown here, so an adaptive model takes the exact step on edges.
      SpanParams sp{s, 1.0f, 1, oow_p, oow_q, std::numeric_limits<float>::infinity()};
      float sw = s;
      model.fill(sp, &sw);
      return sw;
    }
  }
  const T b = s * oow_q;
  return b / ((T(1) - s) * oow_p + b);
}

// The point where row yc meets the edge line p -> q, with its attributes. Always inlined, as
// centre_box (setup.cpp) is: returned through the stack, its 4-byte stores were copied out with
// 16-byte loads that the processor cannot forward from them.
template <class T>
[[gnu::always_inline]] inline SpanEndT<T> on_edge(const WindowVertexT<T>& p, const WindowVertexT<T>& q, T yc, EdgeMode mode, const TwModel& model) {
  const T s = (yc - p.y) / (q.y - p.y);
  SpanEndT<T> e;
  e.x = p.x + s * (q.x - p.x);
  e.z = p.z + s * (q.z - p.z);
  e.oow = p.oow + s * (q.oow - p.oow);
  const T sw = edge_tw(s, p.oow, q.oow, mode, model);
  e.normal = p.normal + sw * (q.normal - p.normal);
  e.position = p.position + sw * (q.position - p.position);
  return e;
}

}  // namespace

template <class T>
void span_ends(const EdgeWalkT<T>& w, T yc, EdgeMode mode, const TwModel& model, SpanEndT<T>& a, SpanEndT<T>& b) {
  // The long edge spans every row; the short one is bottom->middle below the middle vertex,
  // middle->top above it (or whichever of the two is not horizontal).
  const WindowVertexT<T>&bottom = *w.bottom, &middle = *w.middle, &top = *w.top;
  a = on_edge(bottom, top, yc, mode, model);
  const bool lower = (yc < middle.y && middle.y > bottom.y) || !(top.y > middle.y);
  b = lower ? on_edge(bottom, middle, yc, mode, model) : on_edge(middle, top, yc, mode, model);
  if (b.x < a.x) std::swap(a, b);
}

#define PCPHONG_RASTER(T)                                                                                   \
  template void span_ends(const EdgeWalkT<T>&, T, EdgeMode, const TwModel&, SpanEndT<T>&, SpanEndT<T>&);
PCPHONG_RASTER(float)
PCPHONG_RASTER(double)
#undef PCPHONG_RASTER

}  // namespace pcphong
