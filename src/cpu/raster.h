// Stage 4, raster: per scanline, the exact covered pixel range from the integer edge functions,
// and the span's two ends on the triangle's edges with their attributes (the paper's edge walk).
#pragma once
#include <algorithm>
#include <utility>

#include "cpu/models/tw_model.h"
#include "cpu/setup.h"

namespace pcphong {

namespace raster_detail {
// floor(n / d) for d > 0. C++ division truncates, and a non-zero remainder has the sign of n: it
// is negative exactly when the quotient was rounded up. Written so, without the branch on n's
// sign, a 1080p frame of MetalRoughSpheresNoTextures runs 10 M fewer instructions (callgrind,
// 769 M -> 759 M).
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) { return n / d - std::int64_t(n % d < 0); }
inline std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return -floor_div(-n, d); }
}  // namespace raster_detail

// Pixels [x0, x1) of row y whose centres pass all three edge tests (the same set a half-space
// test over the bounding box gives), limited to [lo_x, hi_x). Empty when x0 >= x1.
struct PixelRange {
  int x0 = 0, x1 = 0;
};

// Inline: once per row of every triangle (MetalRoughSpheresNoTextures at 1080p: 0.7 M calls a
// frame; 697 M instructions a frame against 700 M as a call, 'tiny' 199 M against 201 M).
template <class T>
inline PixelRange covered_range(const SetupTriangleT<T>& t, int y, int lo_x, int hi_x) {
  std::int64_t lo = lo_x, hi = hi_x - 1;  // inclusive pixel bounds
  const std::int64_t Y = std::int64_t(y) * 256;
  for (const CoverageEdge& e : t.e) {
    // Covered when a*256*px + k >= 0.
    const std::int64_t k = e.b * Y + e.c;
    if (e.a > 0) lo = std::max(lo, raster_detail::ceil_div(-k, e.a * 256));
    else if (e.a < 0) hi = std::min(hi, raster_detail::floor_div(k, -e.a * 256));
    else if (k < 0) return {0, 0};
  }
  if (lo > hi) return {0, 0};
  return {int(lo), int(hi + 1)};
}

// covered_range of rows y0, y0 + 1, ... in turn, without its divisions a row: each edge's bound
// floor(k / d) (d = |a| 256, k = b Y + c) is stepped as k grows by b 256 a row, as a quotient and a
// remainder in [0, d) (Bresenham's), so every row gets the same integers covered_range divides
// out. Set-up takes two divisions an edge, so it pays from three rows on; tall, thin triangles,
// the spans of a dense mesh (built-in 'shells': 14 rows a triangle), had waited on three 64-bit
// divisions a row (perf: most of the raster loop's samples on the instructions after idiv).
class RowCoverage {
 public:
  template <class T>
  RowCoverage(const SetupTriangleT<T>& t, int y0) {
    const std::int64_t Y = std::int64_t(y0) * 256;
    for (int i = 0; i < 3; ++i) {
      const CoverageEdge& e = t.e[i];
      Bound& b = bound_[i];
      const std::int64_t k = e.b * Y + e.c, step = e.b * 256;
      b.side = e.a > 0 ? 1 : e.a < 0 ? -1 : 0;
      if (b.side == 0) {  // the row's k itself, tested for k >= 0
        b.q = k, b.dq = step, b.d = 1;
        continue;
      }
      b.d = (e.a > 0 ? e.a : -e.a) * 256;
      b.q = raster_detail::floor_div(k, b.d), b.r = k - b.q * b.d;
      b.dq = raster_detail::floor_div(step, b.d), b.dr = step - b.dq * b.d;
    }
  }
  // This row's range, limited to [lo_x, hi_x); the next call gives the next row's.
  PixelRange next(int lo_x, int hi_x) {
    std::int64_t lo = lo_x, hi = hi_x - 1;
    bool outside = false;
    for (Bound& b : bound_) {
      if (b.side > 0) lo = std::max(lo, -b.q);  // ceil(-k / d) = -floor(k / d)
      else if (b.side < 0) hi = std::min(hi, b.q);
      else outside = outside || b.q < 0;
      b.r += b.dr;
      const bool carry = b.r >= b.d;
      b.r -= carry ? b.d : 0;
      b.q += b.dq + std::int64_t(carry);
    }
    if (outside || lo > hi) return {0, 0};
    return {int(lo), int(hi + 1)};
  }

 private:
  struct Bound {
    std::int64_t q = 0, r = 0, dq = 0, dr = 0, d = 1;
    int side = 0;  // 1: a lower bound on x (a > 0), -1: an upper one (a < 0), 0: a = 0, q is k
  };
  Bound bound_[3];
};

// Rows [y0, y1) the triangle's snapped bounding box touches, limited to [lo, hi).
struct RowRange {
  int y0 = 0, y1 = 0;
};
// Inline: two calls per triangle, one to bin it and one to draw it (MetalRoughSpheresNoTextures:
// 0.9 M calls a frame).
template <class T>
RowRange covered_rows(const SetupTriangleT<T>& t, int lo, int hi) {
  return {std::clamp(t.row0, lo, hi), std::clamp(t.row1, lo, hi)};
}

// One end of a span: where the scanline meets an edge, with the attributes there.
// Laid out as WindowVertexT is, so that the wide span_ends finds each attribute in the same lane
// of the edge's vertices and of its end (raster.cpp).
template <class T>
struct SpanEndT {
  T x = 0;    // window x
  T y = 0;    // where the edge's lerp puts the row: its centre up to rounding (not read)
  T z = 0;    // window depth (screen-linear)
  T oow = 1;  // 1 / Z, screen-linear
  Vec3<T> normal{T(0)}, position{T(0)};
};
using SpanEnd = SpanEndT<float>;

// A covered row of a triangle, with its span's ends (draw.cpp's covered_row_spans and
// add_span_ends, a triangle's rows at a time; or the rows kernel's, shade_wide_rows-inl.h).
template <class T>
struct RowSpan {
  int y;
  PixelRange px;
  SpanEndT<T> a, b;
};

// How attribute values along an edge are found: perspective-correct by the exact formula (the
// default), by the span model itself (--approximate-edges), or screen-linear (affine).
enum class EdgeMode { Exact, Model, ScreenLinear };

// The two edges a scanline crosses, chosen once per triangle from the unsnapped vertices sorted
// by y. Rows beyond the float triangle (possible after snapping) extrapolate along the same edge
// lines, which keeps every attribute on the triangle's plane. It points into the triangle's
// record, which outlives it (copies of the three vertices cost more than the walk: 'tiny', perf).
template <class T>
struct EdgeWalkT {
  const WindowVertexT<T>* bottom = nullptr;  // the three, sorted by window y
  const WindowVertexT<T>* middle = nullptr;
  const WindowVertexT<T>* top = nullptr;
  bool degenerate = false;
};
template <class T>
inline EdgeWalkT<T> make_edge_walk(const SetupTriangleT<T>& t) {
  // Sorted by y, equal ones kept in record order: the insertion sort std::sort runs on three
  // elements, written out (as a call it moved the pointers through memcpy: 3 % of the raster
  // stage's instructions on MetalRoughSpheresNoTextures, callgrind).
  const WindowVertexT<T>* v[3] = {&t.v[0], &t.v[1], &t.v[2]};
  if (v[1]->y < v[0]->y) std::swap(v[0], v[1]);
  if (v[2]->y < v[1]->y) {
    std::swap(v[1], v[2]);
    if (v[1]->y < v[0]->y) std::swap(v[0], v[1]);
  }
  EdgeWalkT<T> w;
  w.bottom = v[0];
  w.middle = v[1];
  w.top = v[2];
  w.degenerate = !(w.top->y > w.bottom->y);
  return w;
}
using EdgeWalk = EdgeWalkT<float>;

// Span ends A (left) and B (right) at window y = row + 0.5. `model` is used with EdgeMode::Model
// only (float).
template <class T>
void span_ends(const EdgeWalkT<T>& walk, T yc, EdgeMode mode, const TwModel& model, SpanEndT<T>& a, SpanEndT<T>& b);
// The same, always by the scalar code (raster.cpp), which the wide code for float must equal.
template <class T>
void span_ends_scalar(const EdgeWalkT<T>& walk, T yc, EdgeMode mode, const TwModel& model, SpanEndT<T>& a,
                      SpanEndT<T>& b);

// The material inputs (setup.h, TriangleInputsT) at the ends of the span span_ends finds at yc:
// along the same edges with the same s and s_w as its other varyings, the left end in `a`.
template <class T>
void input_span_ends(const EdgeWalkT<T>& walk, const SetupTriangleT<T>& t, const TriangleInputsT<T>& inputs, T yc,
                     EdgeMode mode, const TwModel& model, const int* used, int used_count, InputVaryingsT<T>& a,
                     InputVaryingsT<T>& b);

// span_ends and input_span_ends at once, for float with exact or screen-linear edges: each edge's s
// and s_w found once for both, the same values (tests/test_interpolate.cpp), and each end written
// where it belongs.
void span_ends_with_inputs(const EdgeWalk& walk, const SetupTriangle& t, const TriangleInputsT<float>& inputs, float yc,
                           EdgeMode mode, const int* used, int used_count, SpanEnd& a, SpanEnd& b, InputVaryingsT<float>& ia,
                           InputVaryingsT<float>& ib);

// The model's view of the pixels [x0, x1) of a span between a and b. Inline: returned through
// memory from a call, its fields were read back before the division's result had been stored
// (half of raster_band's own time on Duck, perf).
inline SpanParams span_params(const SpanEnd& a, const SpanEnd& b, int x0, int x1) {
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
