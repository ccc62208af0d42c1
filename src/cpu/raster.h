// Stage 4, raster: per scanline, the exact covered pixel range from the integer edge functions,
// and the span's two ends on the triangle's edges with their attributes (the paper's edge walk).
#pragma once
#include "cpu/models/tw_model.h"
#include "cpu/setup.h"

namespace pcphong {

// Pixels [x0, x1) of row y whose centres pass all three edge tests (the same set a half-space
// test over the bounding box gives), limited to [0, width). Empty when x0 >= x1.
struct PixelRange {
  int x0 = 0, x1 = 0;
};
PixelRange covered_range(const SetupTriangle& t, int y, int width);

// Rows [y0, y1) the triangle's snapped bounding box touches, limited to [0, height).
struct RowRange {
  int y0 = 0, y1 = 0;
};
RowRange covered_rows(const SetupTriangle& t, int height);

// One end of a span: where the scanline meets an edge, with the attributes there.
struct SpanEnd {
  float x = 0;      // window x
  float z = 0;      // window depth (screen-linear)
  float oow = 1;    // 1 / Z, screen-linear
  glm::vec3 normal{0.0f}, position{0.0f};
};

// How attribute values along an edge are found: perspective-correct by the exact formula (the
// default), by the span model itself (--approximate-edges), or screen-linear (affine).
enum class EdgeMode { Exact, Model, ScreenLinear };

// The two edges a scanline crosses, chosen once per triangle from the unsnapped vertices sorted
// by y. Rows beyond the float triangle (possible after snapping) extrapolate along the same edge
// lines, which keeps every attribute on the triangle's plane.
struct EdgeWalk {
  WindowVertex bottom, middle, top;  // sorted by window y
  bool degenerate = false;
};
EdgeWalk make_edge_walk(const SetupTriangle& t);

// Span ends A (left) and B (right) at window y = row + 0.5.
void span_ends(const EdgeWalk& walk, float yc, EdgeMode mode, const TwModel& model, SpanEnd& a, SpanEnd& b);

// The model's view of the pixels [x0, x1) of a span between a and b.
SpanParams span_params(const SpanEnd& a, const SpanEnd& b, int x0, int x1);

}  // namespace pcphong
