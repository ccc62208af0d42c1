#include "cpu/raster.h"

#include <algorithm>
#include <span>
#include <cmath>
#include <cstddef>
#include <cstring>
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
  e.y = p.y + s * (q.y - p.y);
  e.z = p.z + s * (q.z - p.z);
  e.oow = p.oow + s * (q.oow - p.oow);
  const T sw = edge_tw(s, p.oow, q.oow, mode, model);
  e.normal = p.normal + sw * (q.normal - p.normal);
  e.position = p.position + sw * (q.position - p.position);
  return e;
}

// The scalar span_ends below is the specification; for float, with exact or screen-linear edges,
// span_ends_wide computes the same values in vectors: both ends' divisions at once, and each
// end's attributes, in WindowVertexT's order, as three vectors of four lanes (x y z oow, nx ny nz
// px, py pz), with the same rounded steps lane by lane as on_edge's (tests/test_interpolate.cpp
// holds them equal). The scalar code, once per row of every triangle, was 12 % of a 1080p Duck
// frame's time (perf); this one is 8 %, and the frame 3-5 % fewer instructions (callgrind).
using Lanes4 = float __attribute__((vector_size(16)));

inline Lanes4 load4(const float* p) {
  Lanes4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// Two lanes built from their values: a copy of 8 bytes into a zeroed vector went through the
// stack, and the 16-byte load that followed could not take the 8-byte store's data (perf: a third
// of span_ends' time).
inline Lanes4 load2(const float* p) { return Lanes4{p[0], p[1], 0.0f, 0.0f}; }

inline void store_lanes(float* p, Lanes4 v, int n) { std::memcpy(p, &v, sizeof(float) * std::size_t(n)); }

// One end: p + f * (q - p) on each lane, f = s for x y z oow and sw for the varyings.
[[gnu::always_inline]] inline void lerp_end(const WindowVertex& p, const WindowVertex& q, float s, float sw, SpanEnd& out) {
  const float* pf = &p.x;
  const float* qf = &q.x;
  float* o = &out.x;
  const Lanes4 f0 = {s, s, s, s}, f1 = {sw, sw, sw, sw};
  const Lanes4 p0 = load4(pf), p1 = load4(pf + 4), p2 = load2(pf + 8);
  const Lanes4 q0 = load4(qf), q1 = load4(qf + 4), q2 = load2(qf + 8);
  store_lanes(o, p0 + f0 * (q0 - p0), 4);
  store_lanes(o + 4, p1 + f1 * (q1 - p1), 4);
  store_lanes(o + 8, p2 + f1 * (q2 - p2), 2);
}

// The two edges row yc crosses (the long one, bottom -> top, in lane 0; the short one in lane 1),
// their s and s_w, and whether the short one's end is the left one (`swapped`).
struct EdgeCrossing {
  const WindowVertex *p_long, *q_long, *p_short, *q_short;
  Lanes4 s, sw;
  bool swapped;
};

[[gnu::always_inline]] inline EdgeCrossing cross_edges(const EdgeWalk& w, float yc, EdgeMode mode) {
  const WindowVertex &bottom = *w.bottom, &middle = *w.middle, &top = *w.top;
  const bool lower = (yc < middle.y && middle.y > bottom.y) || !(top.y > middle.y);
  const WindowVertex& p_short = lower ? bottom : middle;
  const WindowVertex& q_short = lower ? middle : top;
  // Lanes 2 and 3 idle.
  const Lanes4 py = {bottom.y, p_short.y, 0.0f, 0.0f}, qy = {top.y, q_short.y, 1.0f, 1.0f};
  const Lanes4 s = (Lanes4{yc, yc, 0.0f, 0.0f} - py) / (qy - py);
  Lanes4 sw = s;
  if (mode == EdgeMode::Exact) {  // edge_tw: b / ((1 - s) oow_p + b), b = s oow_q
    const Lanes4 oow_p = {bottom.oow, p_short.oow, 1.0f, 1.0f}, oow_q = {top.oow, q_short.oow, 1.0f, 1.0f};
    const Lanes4 one = {1.0f, 1.0f, 1.0f, 1.0f};
    const Lanes4 q = s * oow_q;
    sw = q / ((one - s) * oow_p + q);
  }
  // a is the left end: the two x are found first (lane 0's arithmetic), so that each end is
  // written where it belongs, not copied there.
  const float x_long = bottom.x + s[0] * (top.x - bottom.x), x_short = p_short.x + s[1] * (q_short.x - p_short.x);
  return {&bottom, &top, &p_short, &q_short, s, sw, x_short < x_long};
}

void span_ends_wide(const EdgeWalk& w, float yc, EdgeMode mode, SpanEnd& a, SpanEnd& b) {
  const EdgeCrossing c = cross_edges(w, yc, mode);
  lerp_end(*c.p_long, *c.q_long, c.s[0], c.sw[0], c.swapped ? b : a);
  lerp_end(*c.p_short, *c.q_short, c.s[1], c.sw[1], c.swapped ? a : b);
}

static_assert(sizeof(WindowVertex) == 10 * sizeof(float) && sizeof(SpanEnd) == 10 * sizeof(float) &&
                  offsetof(SpanEnd, normal) == offsetof(WindowVertex, normal) &&
                  offsetof(SpanEnd, position) == offsetof(WindowVertex, position) && offsetof(SpanEnd, oow) == 3 * sizeof(float),
              "span_ends_wide reads a vertex and writes an end lane for lane");

// on_edge's arithmetic for the material inputs: the edge point's x and its inputs.
template <class T>
T inputs_on_edge(const WindowVertexT<T>& p, const WindowVertexT<T>& q, const InputVaryingsT<T>& ip,
                 const InputVaryingsT<T>& iq, T yc, EdgeMode mode, const TwModel& model, const int* used, int used_count,
                 InputVaryingsT<T>& out) {
  const T s = (yc - p.y) / (q.y - p.y);
  const T sw = edge_tw(s, p.oow, q.oow, mode, model);
  for (const int k : std::span(used, std::size_t(used_count))) out.v[k] = ip.v[k] + sw * (iq.v[k] - ip.v[k]);
  return p.x + s * (q.x - p.x);
}

}  // namespace

template <class T>
void input_span_ends(const EdgeWalkT<T>& w, const SetupTriangleT<T>& t, const TriangleInputsT<T>& in, T yc,
                     EdgeMode mode, const TwModel& model, const int* used, int used_count, InputVaryingsT<T>& a,
                     InputVaryingsT<T>& b) {
  auto at = [&](const WindowVertexT<T>* v) -> const InputVaryingsT<T>& { return in.at[v - t.v]; };
  const WindowVertexT<T>&bottom = *w.bottom, &middle = *w.middle, &top = *w.top;
  const T xa = inputs_on_edge(bottom, top, at(w.bottom), at(w.top), yc, mode, model, used, used_count, a);
  const bool lower = (yc < middle.y && middle.y > bottom.y) || !(top.y > middle.y);
  const T xb = lower ? inputs_on_edge(bottom, middle, at(w.bottom), at(w.middle), yc, mode, model, used, used_count, b)
                     : inputs_on_edge(middle, top, at(w.middle), at(w.top), yc, mode, model, used, used_count, b);
  if (xb < xa) std::swap(a, b);
}

void span_ends_with_inputs(const EdgeWalk& w, const SetupTriangle& t, const TriangleInputsT<float>& in, float yc,
                           EdgeMode mode, const int* used, int used_count, SpanEnd& a, SpanEnd& b, InputVaryingsT<float>& ia,
                           InputVaryingsT<float>& ib) {
  const EdgeCrossing c = cross_edges(w, yc, mode);
  lerp_end(*c.p_long, *c.q_long, c.s[0], c.sw[0], c.swapped ? b : a);
  lerp_end(*c.p_short, *c.q_short, c.s[1], c.sw[1], c.swapped ? a : b);
  auto lerp_inputs = [&](const WindowVertex* p, const WindowVertex* q, float sw, InputVaryingsT<float>& out) {
    const InputVaryingsT<float> &ip = in.at[p - t.v], &iq = in.at[q - t.v];
    for (const int k : std::span(used, std::size_t(used_count))) out.v[k] = ip.v[k] + sw * (iq.v[k] - ip.v[k]);
  };
  lerp_inputs(c.p_long, c.q_long, c.sw[0], c.swapped ? ib : ia);
  lerp_inputs(c.p_short, c.q_short, c.sw[1], c.swapped ? ia : ib);
}

template <class T>
void span_ends_scalar(const EdgeWalkT<T>& w, T yc, EdgeMode mode, const TwModel& model, SpanEndT<T>& a, SpanEndT<T>& b) {
  // The long edge spans every row; the short one is bottom->middle below the middle vertex,
  // middle->top above it (or whichever of the two is not horizontal).
  const WindowVertexT<T>&bottom = *w.bottom, &middle = *w.middle, &top = *w.top;
  a = on_edge(bottom, top, yc, mode, model);
  const bool lower = (yc < middle.y && middle.y > bottom.y) || !(top.y > middle.y);
  b = lower ? on_edge(bottom, middle, yc, mode, model) : on_edge(middle, top, yc, mode, model);
  if (b.x < a.x) std::swap(a, b);
}

template <class T>
void span_ends(const EdgeWalkT<T>& w, T yc, EdgeMode mode, const TwModel& model, SpanEndT<T>& a, SpanEndT<T>& b) {
  if constexpr (std::is_same_v<T, float>)
    if (mode != EdgeMode::Model) return span_ends_wide(w, yc, mode, a, b);
  span_ends_scalar(w, yc, mode, model, a, b);
}

#define PCPHONG_RASTER(T)                                                                                   \
  template void span_ends(const EdgeWalkT<T>&, T, EdgeMode, const TwModel&, SpanEndT<T>&, SpanEndT<T>&); \
  template void span_ends_scalar(const EdgeWalkT<T>&, T, EdgeMode, const TwModel&, SpanEndT<T>&, SpanEndT<T>&); \
  template void input_span_ends(const EdgeWalkT<T>&, const SetupTriangleT<T>&, const TriangleInputsT<T>&, T, EdgeMode, \
                                const TwModel&, const int*, int, InputVaryingsT<T>&, InputVaryingsT<T>&);
PCPHONG_RASTER(float)
PCPHONG_RASTER(double)
#undef PCPHONG_RASTER

}  // namespace pcphong
