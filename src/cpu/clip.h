// Stage 2, clip: homogeneous Sutherland-Hodgman against the six planes of the view volume
// (GL 4.6 core spec. 13.7), with llvmpipe's arithmetic (MESA.md, "Clipping").
#pragma once
#include <array>

#include "cpu/transform.h"

namespace pcphong {

// A convex polygon after clipping. A triangle gains at most one vertex per plane (nine in all);
// the spare room keeps a float-degenerate polygon, whose signs may alternate, in bounds.
template <class T>
struct ClipPolygonT {
  static constexpr int kCapacity = 16;
  std::array<ClipVertexT<T>, kCapacity> v;
  int count = 0;
};
using ClipPolygon = ClipPolygonT<float>;

// How attributes of the vertices the clipper makes are computed:
//  Smooth: linear in clip space, t from the clip distances (perspective-correct by construction).
//  NoPerspective: llvmpipe re-derives t in screen space on the first axis whose clip-space values
//  differ, and writes 0 where that t is undefined (MESA.md; measured on 50,000 triangles).
enum class ClipAttributes { Smooth, NoPerspective };

// Clip distance k: w-x, x+w, w-y, y+w, z+w, w-z.
template <class T>
T clip_distance(const Vec4<T>& p, int plane) {
  switch (plane) {
    case 0: return p.w - p.x;
    case 1: return p.x + p.w;
    case 2: return p.w - p.y;
    case 3: return p.y + p.w;
    case 4: return p.z + p.w;
    default: return p.w - p.z;
  }
}

// Outcode bit k is set when clip distance k is negative. Inline and without branches: the vertex
// loop tests every vertex, a vector of vertices at a time (transform.cpp).
template <class T>
unsigned outcode(const Vec4<T>& clip) {
  unsigned code = 0;
  for (int k = 0; k < 6; ++k) code |= unsigned(clip_distance(clip, k) < T(0)) << k;
  return code;
}

// Clips triangle (a, b, c). Returns false when nothing is left (all vertices outside one plane,
// fewer than three vertices, or a NaN/Inf clip distance, which discards the triangle).
template <class T>
bool clip_triangle(const ClipVertexT<T>& a, const ClipVertexT<T>& b, const ClipVertexT<T>& c, ClipAttributes mode,
                   ClipPolygonT<T>& out);

// Clips line (a, b) as llvmpipe's draw module does (draw_pipe_clip.c, do_clip_line: no guard band
// for GL, whose rasterizer state leaves point_line_tri_clip off): over the planes set in the OR of
// the outcodes, in order, t_a = max(d_a / (d_a - d_b)) where d_a < 0 and t_b likewise; dropped
// when t_a + t_b >= 1, when both outcodes share a bit, or when a clip distance is NaN or Inf. An
// endpoint outside is replaced by a + t_a (b - a) (b + t_b (a - b)), attributes as clip_triangle
// makes them. Returns false when nothing is left.
template <class T>
bool clip_line(const ClipVertexT<T>& a, const ClipVertexT<T>& b, ClipAttributes mode, ClipVertexT<T>& out_a,
               ClipVertexT<T>& out_b);

// A point is drawn only when its vertex is inside every plane (draw_pipe_clip.c, clip_point).
template <class T>
bool point_inside(const ClipVertexT<T>& p) {
  for (int k = 0; k < 6; ++k)
    if (!(clip_distance(p.clip, k) >= T(0))) return false;  // outside, or NaN
  return true;
}

}  // namespace pcphong
