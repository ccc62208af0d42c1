#include "cpu/clip.h"

#include <cmath>
#include <limits>

namespace pcphong {
namespace {


// a + t (b - a) per component, every step rounded (no FMA): the clipper's arithmetic.
template <class V, class T>
V lerp(const V& a, const V& b, T t) {
  return a + t * (b - a);
}

// llvmpipe's screen-space re-derivation for noperspective attributes (MESA.md): on the first
// axis k whose clip-space values differ, t = (m_k/m_w - a_k/a_w) / (b_k/b_w - a_k/a_w).
template <class T>
T screen_t(const ClipVertexT<T>& made, const ClipVertexT<T>& from, const ClipVertexT<T>& to, T clip_t, bool& undefined) {
  undefined = false;
  int k = -1;
  if (from.clip.x != to.clip.x) k = 0;
  else if (from.clip.y != to.clip.y) k = 1;
  if (k < 0) return clip_t;
  const T a = from.clip[k] / from.clip.w, b = to.clip[k] / to.clip.w, m = made.clip[k] / made.clip.w;
  const T t = (m - a) / (b - a);
  if (!std::isfinite(t)) undefined = true;

  return t;
}

template <class T>
ClipVertexT<T> intersect(const ClipVertexT<T>& from, const ClipVertexT<T>& to, T t, ClipAttributes mode) {
  ClipVertexT<T> v;
  v.made_by_clipper = true;
  v.clip = lerp(from.clip, to.clip, t);
  T ta = t;
  bool undefined = false;
  if (mode == ClipAttributes::NoPerspective) ta = screen_t(v, from, to, t, undefined);
  if (undefined) {
    // An edge along an earlier clip plane has one screen position on axis k at both ends, so t is
    // 0/0 or x/0. llvmpipe carries the resulting NaN into the attribute, and on into every vertex
    // later planes make from this one; the shader then sees a NaN normal, N.L > 0 fails for every
    // light, and the pixel is ambient only. Measured on the horizon and corridor scenes: with 0
    // instead of NaN, 14-90 % of their pixels differed from llvmpipe; with NaN, none by > 1 LSB.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    v.normal = Vec3<T>(nan);
    v.position = Vec3<T>(nan);
    // The material inputs too: NaN here and in every vertex later made from this one, so the
    // base colour of those triangles' pixels is NaN, and so is their colour (shade_inputs.cpp
    // writes it as the 0 an 8-bit target stores). Zeros here matched no more than this vertex:
    // the vertices made from it later lerped them back to colours (checker, plane-noperspective:
    // 13 % of pixels up to 9 LSB off llvmpipe).
    for (T& x : v.inputs.v) x = nan;
  } else {
    v.normal = lerp(from.normal, to.normal, ta);
    v.position = lerp(from.position, to.position, ta);
    for (int k = 0; k < kInputVaryings; ++k) v.inputs.v[k] = from.inputs.v[k] + ta * (to.inputs.v[k] - from.inputs.v[k]);
  }
  return v;
}

// One Sutherland-Hodgman pass, always interpolating from the endpoint closer to the plane:
// interpolating from the far one loses whole pixel columns on long slivers (MESA.md).
template <class T>
int clip_against(const ClipVertexT<T>* in, int n, int plane, ClipAttributes mode, ClipVertexT<T>* out) {
  int m = 0;
  for (int i = 0; i < n && m + 2 <= ClipPolygonT<T>::kCapacity; ++i) {
    const ClipVertexT<T>& prev = in[i];
    const ClipVertexT<T>& cur = in[(i + 1) % n];
    const T dp = clip_distance(prev.clip, plane), dc = clip_distance(cur.clip, plane);
    if (dp >= T(0)) out[m++] = prev;
    if ((dp < T(0)) == (dc < T(0))) continue;
    const T denom = dc - dp;
    if (dc < T(0)) {  // going out
      out[m++] = -dc < dp ? intersect(cur, prev, dc / denom, mode) : intersect(prev, cur, -dp / denom, mode);
    } else {          // coming in
      out[m++] = -dp < dc ? intersect(prev, cur, -dp / denom, mode) : intersect(cur, prev, dc / denom, mode);
    }
  }
  return m;
}

}  // namespace

template <class T>
bool clip_triangle(const ClipVertexT<T>& a, const ClipVertexT<T>& b, const ClipVertexT<T>& c, ClipAttributes mode,
                   ClipPolygonT<T>& out) {
  for (const ClipVertexT<T>* v : {&a, &b, &c})
    for (int k = 0; k < 6; ++k)
      if (!std::isfinite(clip_distance(v->clip, k))) return false;
  const unsigned ca = outcode(a.clip), cb = outcode(b.clip), cc = outcode(c.clip);
  if (ca & cb & cc) return false;
  out.v[0] = a;
  out.v[1] = b;
  out.v[2] = c;
  out.count = 3;
  const unsigned planes = ca | cb | cc;
  ClipPolygonT<T> scratch;
  for (int k = 0; k < 6 && out.count >= 3; ++k) {
    if (!(planes & (1u << k))) continue;
    scratch.count = clip_against(out.v.data(), out.count, k, mode, scratch.v.data());
    out = scratch;
  }
  return out.count >= 3;
}

template <class T>
bool clip_line(const ClipVertexT<T>& a, const ClipVertexT<T>& b, ClipAttributes mode, ClipVertexT<T>& out_a,
               ClipVertexT<T>& out_b) {
  for (const ClipVertexT<T>* v : {&a, &b})
    for (int k = 0; k < 6; ++k)
      if (!std::isfinite(clip_distance(v->clip, k))) return false;
  const unsigned ca = outcode(a.clip), cb = outcode(b.clip);
  if (ca & cb) return false;
  T ta = 0, tb = 0;
  for (int k = 0; k < 6; ++k) {
    if (!((ca | cb) & (1u << k))) continue;
    const T da = clip_distance(a.clip, k), db = clip_distance(b.clip, k);
    if (db < T(0)) tb = std::max(tb, db / (db - da));
    if (da < T(0)) ta = std::max(ta, da / (da - db));
    if (ta + tb >= T(1)) return false;
  }
  out_a = ca ? intersect(a, b, ta, mode) : a;
  out_b = cb ? intersect(b, a, tb, mode) : b;
  return true;
}

template bool clip_line(const ClipVertexT<float>&, const ClipVertexT<float>&, ClipAttributes, ClipVertexT<float>&,
                        ClipVertexT<float>&);
template bool clip_line(const ClipVertexT<double>&, const ClipVertexT<double>&, ClipAttributes, ClipVertexT<double>&,
                        ClipVertexT<double>&);
template bool clip_triangle(const ClipVertexT<float>&, const ClipVertexT<float>&, const ClipVertexT<float>&,
                            ClipAttributes, ClipPolygonT<float>&);
template bool clip_triangle(const ClipVertexT<double>&, const ClipVertexT<double>&, const ClipVertexT<double>&,
                            ClipAttributes, ClipPolygonT<double>&);

}  // namespace pcphong
