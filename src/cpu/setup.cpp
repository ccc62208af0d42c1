#include "cpu/setup.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "cpu/clip.h"
#include "cpu/draw.h"
#include "cpu/shade_wide.h"
#include "cpu/vertex_lighting.h"

namespace pcphong {

std::vector<std::uint8_t> band_owners(std::int64_t bands, const std::vector<double>& shares) {
  // In whole units of 1/4096, so that equal shares tie exactly and the lowest index wins the tie.
  std::vector<std::int64_t> weight(shares.size()), credit(shares.size(), 0);
  std::int64_t total = 0;
  for (std::size_t i = 0; i < shares.size(); ++i) total += weight[i] = std::max<std::int64_t>(1, std::llround(shares[i] * 4096.0));
  std::vector<std::uint8_t> owner(std::size_t(std::max<std::int64_t>(bands, 0)));
  for (std::uint8_t& o : owner) {
    for (std::size_t i = 0; i < weight.size(); ++i) credit[i] += weight[i];
    const std::size_t most = std::size_t(std::max_element(credit.begin(), credit.end()) - credit.begin());
    o = std::uint8_t(most);
    credit[most] -= total;
  }
  return owner;
}

FilterShare filter_share(const RowShare& share) {
  FilterShare f;
  f.band_shift = share.band_shift;
  for (int b = 0; b < 64; ++b)
    if (!share.owns(b)) f.owned &= ~(std::uint64_t(1) << b);
  return f;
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

namespace {

// The pixel centres in a snapped triangle's bounding box, as pixel indices [x0, x1] x [y0, y1].
struct CentreBox {
  std::int64_t x0, x1, y0, y1;
};

// No default member values, like Edge's: set-up declares one per triangle and writes every field
// before it is read, and a zero fill first was a `rep stos`, a third of the set-up loop's own time
// ('tiny', perf).
struct SnappedTriangle {
  Edge e[3];          // p[i] -> p[i + 1] of a, b, c snapped, counter-clockwise (a, c, b when !ccw)
  CentreBox box;
  bool ccw;           // (a, b, c) counter-clockwise in window coordinates
  bool front_facing;
};

// The pixel centres (multiples of 256 in fixed point, snap()) in the snapped bounding box, as pixel
// indices [x0, x1] x [y0, y1] (ceil(lo / 256) .. floor(hi / 256) by arithmetic shifts); empty
// when x0 > x1 or y0 > y1. A triangle whose box holds none covers no pixel, and is dropped before
// its edges and planes are set up (scenes of sub-pixel triangles: 'tiny', MetalRoughSpheresNoTextures).
// Always inlined: returned through the stack, its 8-byte stores were read back as 16-byte loads,
// which the processor cannot forward (perf: a third of snap_triangle's time on 'tiny').
[[gnu::always_inline]] inline CentreBox centre_box(const FixedPoint p[3]) {
  return {-((-std::min({p[0].x, p[1].x, p[2].x})) >> 8), std::max({p[0].x, p[1].x, p[2].x}) >> 8,
          -((-std::min({p[0].y, p[1].y, p[2].y})) >> 8), std::max({p[0].y, p[1].y, p[2].y}) >> 8};
}

// Whether a triangle whose box holds at most a few centres covers one of them: each is tested
// against the three edge functions (the test covered_range applies row by row). Larger boxes
// answer true without a test. A triangle that covers no pixel is dropped before its planes are set
// up (MetalRoughSpheresNoTextures at 1080p: 807,236 triangles had a centre in their box, far fewer
// covered one).
[[gnu::always_inline]] inline bool covers_a_centre(const CentreBox& box, const Edge e[3]) {
  constexpr std::int64_t kMaxTested = 4;
  if ((box.x1 - box.x0 + 1) * (box.y1 - box.y0 + 1) > kMaxTested) return true;
  for (std::int64_t y = box.y0; y <= box.y1; ++y)
    for (std::int64_t x = box.x0; x <= box.x1; ++x) {
      bool inside = true;
      for (int i = 0; i < 3 && inside; ++i) inside = e[i].a * (x * 256) + e[i].b * (y * 256) + e[i].c + e[i].bias >= 0;
      if (inside) return true;
    }
  return false;
}

// The terms llvmpipe's setup shares between all planes of a triangle (lp_state_setup.c,
// init_args): v0's position relative to the pixel centre and the edge deltas over the area.
// Every step is a separate rounded multiply or subtract, as the setup code is written.
template <class T>
struct PlaneBasis {
  T x0_center, y0_center, dx01_ooa, dy01_ooa, dx20_ooa, dy20_ooa;
};

template <class T>
PlaneBasis<T> plane_basis(const WindowVertexT<T>& v0, const WindowVertexT<T>& v1, const WindowVertexT<T>& v2) {
  const T dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
  const T dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
  const T e = dx01 * dy20, f = dy01 * dx20;
  const T ooa = T(1) / (e - f);
  return {v0.x - T(0.5), v0.y - T(0.5), dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa};
}

// calc_coef4: the plane through (v0, a0), (v1, a1), (v2, a2).
template <class T>
PlaneT<T> plane(const PlaneBasis<T>& b, T a0, T a1, T a2) {
  const T da01 = a0 - a1, da20 = a2 - a0;
  PlaneT<T> p;
  p.dadx = da01 * b.dy20_ooa - da20 * b.dy01_ooa;
  p.dady = da20 * b.dx01_ooa - da01 * b.dx20_ooa;
  p.a0 = a0 - (p.dadx * b.x0_center + p.dady * b.y0_center);
  return p;
}

template <class T>
void setup_planes(const WindowVertexT<T>* v[3], VaryingPlanes varyings, SetupTriangleT<T>& out) {
  const PlaneBasis<T> basis = plane_basis(*v[0], *v[1], *v[2]);
  out.z = plane(basis, v[0]->z, v[1]->z, v[2]->z);
  out.oow = plane(basis, v[0]->oow, v[1]->oow, v[2]->oow);
  if (varyings == VaryingPlanes::None) {  // unused; zeros rather than whatever the memory held
    for (PlaneT<T>& p : out.varying) p = {T(0), T(0), T(0)};
    return;
  }
  const bool perspective = varyings == VaryingPlanes::Perspective;
  for (int k = 0; k < 6; ++k) {
    T a[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = k < 3 ? v[i]->normal[k] : v[i]->position[k - 3];
      if (perspective) a[i] = a[i] * v[i]->oow;  // apply_perspective_corr: premultiplied by 1/w
    }
    out.varying[k] = plane(basis, a[0], a[1], a[2]);
  }
}

// The edges, box and facing of a triangle whose vertices are snapped (snap()), and the tests that
// drop it: snap_triangle's second half, and all that setup_triangles runs on a triangle inside the
// view volume, whose vertices the vertex loop snapped once each (InstanceVertices::snapped), not
// once for each of the triangles that share them (about two a vertex on
// MetalRoughSpheresNoTextures). Always inlined into that loop (a call per triangle cost 4 % of
// that scene's 1080p frame, callgrind). `filtered`: the wide filter has decided the triangle
// (FilterResult::decided) and kept it, and the search for a covered centre, whose branches the
// processor cannot predict, is not made again; the tests before it pass again, at little cost.
[[gnu::always_inline]] inline bool snapped_triangle(FixedPoint pa, FixedPoint pb, FixedPoint pc, bool mirrored, CullMode cull,
                                                    const RowShare& share, SnappedTriangle& out, bool filtered = false) {
  // Facing first, then the box: a back face (half the triangles of a closed mesh) is dropped after
  // two multiplications, before its box is found ('tiny': 3 % fewer instructions a 1080p frame).
  const std::int64_t area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
  if (area == 0) return false;  // zero snapped area: dropped (MESA.md)
  const bool ccw = area > 0;
  const bool front_facing = ccw != mirrored;  // glFrontFace(GL_CCW), or GL_CW for a mirrored instance
  if (cull == CullMode::Back && !front_facing) return false;
  // The snapped positions stay in locals: only the edges, box and facing go into `out`.
  const FixedPoint snapped[3] = {pa, pb, pc};
  const CentreBox box = centre_box(snapped);
  if (box.x0 > box.x1 || box.y0 > box.y1) return false;  // no pixel centre in its box: covers none
  if (!share.touches(box.y0, box.y1)) return false;       // another thread's rows only
  const FixedPoint p1 = ccw ? pb : pc, p2 = ccw ? pc : pb;  // counter-clockwise: (a, c, b) when not
  out.e[0] = make_edge(pa, p1);
  out.e[1] = make_edge(p1, p2);
  out.e[2] = make_edge(p2, pa);
  out.box = box;
  out.ccw = ccw;
  out.front_facing = front_facing;
  return filtered || covers_a_centre(box, out.e);
}

// Whether a triangle of three snapped vertices lies in one band that `share` does not own: each
// vertex's row floor(y / 256) falls in the same band, so every pixel centre in its box does too
// (its rows are ceil(min y / 256) .. floor(max y / 256)), and snapped_triangle would drop it, by
// its box or by share.touches, after its facing, area and box. On two threads half the triangles
// of a scene of small ones are another thread's: this test, on the y coordinates alone, drops
// them for a few instructions.
[[gnu::always_inline]] inline bool in_another_band(std::int32_t y0, std::int32_t y1, std::int32_t y2,
                                                   const RowShare& share) {
  const std::int64_t band = share.band(y0 >> 8);  // arithmetic shifts: floor(y / 256)
  return band == share.band(y1 >> 8) && band == share.band(y2 >> 8) && !share.owns(band);
}

// The first half of set-up, on the triangle's three window positions alone: snapped to fixed point,
// with the tests that drop most triangles of small-triangle scenes (no pixel centre in the box,
// zero snapped area, back-facing under CullMode::Back, no pixel centre covered), made before a
// set-up record is written.
template <class T>
bool snap_triangle(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, bool mirrored,
                   CullMode cull, const RowShare& share, SnappedTriangle& out) {
  // After clipping every window position lies within the viewport (at most 16384 px) up to
  // rounding; one that is not finite or beyond 2^22 px can only come from clip arithmetic that
  // overflowed, and it would overflow the 64-bit edge functions below (found by the fuzzer).
  // Such a triangle is discarded, as llvmpipe discards one with a NaN or Inf clip distance.
  constexpr T kLimit = T(1 << 22);
  for (const WindowVertexT<T>* v : {&a, &b, &c})
    if (!(std::abs(v->x) < kLimit && std::abs(v->y) < kLimit)) return false;
  return snapped_triangle(snap(a.x, a.y), snap(b.x, b.y), snap(c.x, c.y), mirrored, cull, share, out);
}

// The second half: the record, with the planes, into `out` (instance and primitive left to the
// caller). Always inlined into setup_triangles' loop (a call per record was 1.5 % of a 1080p frame
// of MetalRoughSpheresNoTextures, 711.4 M -> 699.7 M instructions, callgrind).
template <class T>
[[gnu::always_inline]] inline void setup_snapped(const WindowVertexT<T>& a, const WindowVertexT<T>& b,
                                                const WindowVertexT<T>& c, const SnappedTriangle& snapped,
                                                SetupTriangleT<T>& out, VaryingPlanes varyings) {
  out.v[0] = a;
  out.v[1] = snapped.ccw ? b : c;
  out.v[2] = snapped.ccw ? c : b;
  out.row0 = int(snapped.box.y0);  // |y| < 2^22 pixels (snap_triangle)
  out.row1 = int(snapped.box.y1 + 1);
  for (int i = 0; i < 3; ++i) out.e[i] = {snapped.e[i].a, snapped.e[i].b, snapped.e[i].c + snapped.e[i].bias};
  out.front_facing = snapped.front_facing;
  // llvmpipe sets its planes up from (v0, v1, v2) when its fixed-point area, the negative of
  // ours, is positive, and from (v1, v0, v2) otherwise (lp_setup_tri.c, triangle_both and
  // triangle_cw with the last vertex provoking); the order changes the planes' rounding.
  const WindowVertexT<T>* plane_order[3] = {&a, &b, &c};
  if (snapped.ccw) std::swap(plane_order[0], plane_order[1]);
  setup_planes(plane_order, varyings, out);
}

}  // namespace

template <class T>
void setup_inputs(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c,
                  const InputVaryingsT<T>& ia, const InputVaryingsT<T>& ib, const InputVaryingsT<T>& ic, bool ccw,
                  VaryingPlanes varyings, TriangleInputsT<T>& out) {
  out.at[0] = ia;
  out.at[1] = ccw ? ib : ic;
  out.at[2] = ccw ? ic : ib;
  // The planes in llvmpipe's vertex order, as setup_snapped orders the others.
  const WindowVertexT<T>* order[3] = {&a, &b, &c};
  const InputVaryingsT<T>* values[3] = {&ia, &ib, &ic};
  if (ccw) {
    std::swap(order[0], order[1]);
    std::swap(values[0], values[1]);
  }
  const PlaneBasis<T> basis = plane_basis(*order[0], *order[1], *order[2]);
  const bool perspective = varyings != VaryingPlanes::Linear;
  for (int k = 0; k < kInputVaryings; ++k) {
    T v[3];
    for (int i = 0; i < 3; ++i) v[i] = perspective ? values[i]->v[k] * order[i]->oow : values[i]->v[k];
    out.plane[k] = plane(basis, v[0], v[1], v[2]);
  }
}

template <class T>
int setup_quad(const FixedPoint (&p)[4], const WindowVertexT<T> (&corner)[4], const InputVaryingsT<T>* corner_inputs,
               VaryingPlanes varyings, VaryingPlanes input_planes, const RowShare& share, std::vector<SetupTriangleT<T>>& out,
               std::vector<TriangleInputsT<T>>* inputs) {
  static constexpr int kHalves[2][3] = {{0, 1, 2}, {0, 2, 3}};
  int appended = 0;
  for (const auto& h : kHalves) {
    SnappedTriangle snapped;
    if (!snapped_triangle(p[h[0]], p[h[1]], p[h[2]], false, CullMode::None, share, snapped)) continue;
    SetupTriangleT<T>& t = out.emplace_back();
    setup_snapped(corner[h[0]], corner[h[1]], corner[h[2]], snapped, t, varyings);
    t.front_facing = true;  // points and lines are front-facing (GL 4.6 core spec. 14.6.1)
    if (inputs) {
      t.inputs = std::uint32_t(inputs->size());
      setup_inputs(corner[h[0]], corner[h[1]], corner[h[2]], corner_inputs[h[0]], corner_inputs[h[1]], corner_inputs[h[2]],
                   snapped.ccw, input_planes, inputs->emplace_back());
    }
    ++appended;
  }
  return appended;
}

template <class T>
bool setup_triangle(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, bool mirrored,
                    CullMode cull, SetupTriangleT<T>& out, VaryingPlanes varyings) {
  SnappedTriangle snapped;
  if (!snap_triangle(a, b, c, mirrored, cull, RowShare{}, snapped)) return false;
  setup_snapped(a, b, c, snapped, out, varyings);
  return true;
}

template <class T>
ClipVertexT<T> clip_vertex(const DrawList& list, const InstanceVertices<T>& v, std::uint32_t i, bool with_inputs) {
  const MeshArrays& mesh = list.items[std::size_t(v.instance)].mesh;
  ClipVertexT<T> c = transform_vertex(v.matrices, mesh.positions[i], mesh.normals[i]);
  if (with_inputs) c.inputs = input_varyings<T>(mesh, i);
  if constexpr (std::is_same_v<T, float>) {  // the vertex shader's outputs, which the clipper interpolates
    const DrawItem& item = list.items[std::size_t(v.instance)];
    if (v.lit && item.inputs) light_vertex_sums(item.material, list.lights, list.orthographic, c.normal, c.position, with_inputs ? &c.inputs : nullptr);
    else if (v.lit) light_vertex(item.material, list.lights, list.orthographic, c.normal, c.position);
  }
  return c;
}

template <class T>
void setup_triangles(const DrawList& list, const InstanceVertices<T>& v, std::size_t begin, std::size_t end,
                     ClipAttributes clip_mode, VaryingPlanes varyings, const RowShare& share,
                     std::vector<SetupTriangleT<T>>& out, std::vector<TriangleInputsT<T>>* inputs) {
  const MeshArrays& mesh = list.items[std::size_t(v.instance)].mesh;
  if (mesh.topology != Topology::Triangles) {
    setup_lines_and_points(list, v, begin, end, clip_mode, varyings, share, out, inputs);
    return;
  }
  const std::vector<WindowVertexT<T>>& window = v.window;
  const bool mirrored = v.matrices.mirrored;
  // Each triangle is snapped and tested first; one that survives is set up in place at the end of
  // `out`: a record of 312 bytes is written only for those (back faces and triangles that cover no
  // pixel centre never get one: MetalRoughSpheresNoTextures at 1080p writes 442,694 records for its
  // 1,040,409 triangles).
  const bool with_inputs = inputs && list.items[std::size_t(v.instance)].inputs;
  // The inputs' planes are those of the interpolation the model stands for: screen-linear for a
  // screen-linear one (affine, plane-noperspective: GLSL noperspective), else over w.
  const VaryingPlanes input_planes = clip_mode == ClipAttributes::NoPerspective ? VaryingPlanes::Linear : VaryingPlanes::Perspective;
  // The material inputs of the triangle being recorded (with_inputs).
  const InputVaryingsT<T>* input_at[3] = {nullptr, nullptr, nullptr};
  auto record = [&](const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c,
                    const SnappedTriangle& snapped, std::uint32_t tri) {
    SetupTriangleT<T>& t = out.emplace_back();
    setup_snapped(a, b, c, snapped, t, varyings);
    t.instance = v.instance;
    t.primitive = tri;
    if (with_inputs) {
      t.inputs = std::uint32_t(inputs->size());
      setup_inputs(a, b, c, *input_at[0], *input_at[1], *input_at[2], snapped.ccw, input_planes, inputs->emplace_back());
    }
  };
  auto emit = [&](const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, std::uint32_t tri) {
    SnappedTriangle snapped;
    if (snap_triangle(a, b, c, mirrored, v.cull, share, snapped)) record(a, b, c, snapped, tri);
  };
  InputVaryingsT<T> corner[3];
  ClipPolygonT<T> poly;
  const bool shared = share.stride > 1;
  auto triangle = [&](std::size_t tri, bool filtered) {
    const std::size_t k = tri * 3;
    const std::uint32_t i0 = mesh.indices[k], i1 = mesh.indices[k + 1], i2 = mesh.indices[k + 2];
    if (v.inside[i0] & v.inside[i1] & v.inside[i2]) {
      if (shared && in_another_band(v.snapped[i0].y, v.snapped[i1].y, v.snapped[i2].y, share)) return;
      SnappedTriangle snapped;
      if (!snapped_triangle(v.snapped[i0], v.snapped[i1], v.snapped[i2], mirrored, v.cull, share, snapped, filtered)) return;
      if (with_inputs) {  // only for a triangle recorded, not for one culled or covering no pixel centre
        const std::uint32_t at[3] = {i0, i1, i2};
        for (int j = 0; j < 3; ++j) {
          corner[j] = vertex_inputs(list, v, at[j]);
          input_at[j] = &corner[j];
        }
      }
      record(window[i0], window[i1], window[i2], snapped, std::uint32_t(tri));
      return;
    }
    auto clip = [&](std::uint32_t i) { return clip_vertex(list, v, i, with_inputs); };
    if (!clip_triangle(clip(i0), clip(i1), clip(i2), clip_mode, poly)) return;
    WindowVertexT<T> fan[ClipPolygonT<T>::kCapacity];
    for (int j = 0; j < poly.count; ++j) to_window(poly.v[j], list.view.viewport, fan[j]);
    // The clipper emits its fan with the provoking (last) vertex last: (p[j-1], p[j], p[0]).
    for (int j = 2; j < poly.count; ++j) {
      input_at[0] = &poly.v[std::size_t(j - 1)].inputs, input_at[1] = &poly.v[std::size_t(j)].inputs;
      input_at[2] = &poly.v[0].inputs;
      emit(fan[j - 1], fan[j], fan[0], std::uint32_t(tri));
    }
  };
  // The wide filter drops, eight at a time and without a branch each, most of the triangles that
  // set-up drops (MetalRoughSpheresNoTextures at 1080p: 597,698 of its 1,040,409), and the others
  // take the scalar path above. Float only: the double path is the reference.
  std::size_t tri = begin;
  if constexpr (std::is_same_v<T, float>)
    if (const SetupFilter filter = setup_filter_for(simd_target()))
      for (const FilterShare bands = filter_share(share); tri + kFilterBlock <= end; tri += kFilterBlock) {
        const FilterResult r = filter(&mesh.indices[tri * 3], v.snapped.data(), mirrored, v.cull, bands);
        for (std::uint32_t kept = r.kept; kept != 0; kept &= kept - 1) {
          const int t = std::countr_zero(kept);
          triangle(tri + std::size_t(t), (r.decided >> t) & 1);
        }
      }
  for (; tri < end; ++tri) triangle(tri, false);
}

template void setup_triangles(const DrawList&, const InstanceVertices<float>&, std::size_t, std::size_t, ClipAttributes,
                              VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<float>>&,
                              std::vector<TriangleInputsT<float>>*);
template void setup_triangles(const DrawList&, const InstanceVertices<double>&, std::size_t, std::size_t, ClipAttributes,
                              VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<double>>&,
                              std::vector<TriangleInputsT<double>>*);
template ClipVertexT<float> clip_vertex(const DrawList&, const InstanceVertices<float>&, std::uint32_t, bool);
template ClipVertexT<double> clip_vertex(const DrawList&, const InstanceVertices<double>&, std::uint32_t, bool);
template int setup_quad(const FixedPoint (&)[4], const WindowVertexT<float> (&)[4], const InputVaryingsT<float>*, VaryingPlanes,
                        VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<float>>&, std::vector<TriangleInputsT<float>>*);
template int setup_quad(const FixedPoint (&)[4], const WindowVertexT<double> (&)[4], const InputVaryingsT<double>*, VaryingPlanes,
                        VaryingPlanes, const RowShare&, std::vector<SetupTriangleT<double>>&, std::vector<TriangleInputsT<double>>*);
template bool setup_triangle(const WindowVertexT<float>&, const WindowVertexT<float>&, const WindowVertexT<float>&, bool,
                             CullMode, SetupTriangleT<float>&, VaryingPlanes);
template bool setup_triangle(const WindowVertexT<double>&, const WindowVertexT<double>&, const WindowVertexT<double>&,
                             bool, CullMode, SetupTriangleT<double>&, VaryingPlanes);

}  // namespace pcphong
