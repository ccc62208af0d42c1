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

}  // namespace pcphong
