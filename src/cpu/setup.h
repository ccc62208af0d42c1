// Stage 3, setup: perspective divide and viewport (GL 4.6 core spec. 13.8.1), snapping to the
// 1/256-pixel grid, integer edge functions with llvmpipe's tie rule, zero-area and face culling.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cpu/transform.h"

namespace pcphong {

// A vertex in window coordinates (GL: origin bottom left, pixel centres at +0.5), unsnapped.
template <class T>
struct WindowVertexT {
  T x = 0, y = 0;  // window position: attributes and depth use these, as llvmpipe does
  T z = 0;         // window depth, depth range [0, 1]
  T oow = 1;       // 1 / w_clip; w_clip is the eye depth Z of METHOD.md for a GL projection
  Vec3<T> normal{T(0)}, position{T(0)};  // eye-space varyings
};
using WindowVertex = WindowVertexT<float>;

// The viewport transform, with llvmpipe's rounding (MESA.md): an original vertex uses
// fma(x * oow, 0.5 * width, x0 + 0.5 * width); a clipper-made one ((x * oow) * sx) + tx with every
// step rounded. oow is a real division, 1 / w.
// Written field by field into `w`, and always inlined: a vertex returned through the stack had
// its small stores read back by 16-byte loads, which the processor cannot forward (perf: most of
// transform_vertices' time on 'tiny').
template <class T>
[[gnu::always_inline]] inline void to_window(const ClipVertexT<T>& v, const ViewportRect& vp, WindowVertexT<T>& w) {
  w.oow = T(1) / v.clip.w;
  const T sx = T(0.5) * T(vp.width), sy = T(0.5) * T(vp.height), sz = T(0.5);
  const T tx = T(vp.x) + sx, ty = T(vp.y) + sy, tz = T(0.5);
  const T nx = v.clip.x * w.oow, ny = v.clip.y * w.oow, nz = v.clip.z * w.oow;
  if (v.made_by_clipper) {
    w.x = nx * sx + tx;
    w.y = ny * sy + ty;
    w.z = nz * sz + tz;
  } else {
    w.x = std::fma(nx, sx, tx);
    w.y = std::fma(ny, sy, ty);
    w.z = std::fma(nz, sz, tz);
  }
  for (int k = 0; k < 3; ++k) {
    w.normal[k] = v.normal[k];
    w.position[k] = v.position[k];
  }
}


// Fixed-point position: window position minus the half-pixel offset, times 256, rounded half to
// even. Pixel (px, py) has its centre at (256 px, 256 py) in these units.
struct FixedPoint {
  std::int64_t x, y;
};
template <class T>
T snap_units(T x) {
  return (x - T(0.5)) * T(256);
}
template <class T>
FixedPoint snap(T x, T y) {
  // llrint rounds half to even in the default rounding mode, as llvmpipe's util_iround does.
  return {std::llrint(snap_units(x)), std::llrint(snap_units(y))};
}
// A snapped position inside the viewport (|x|, |y| < 2^15 pixels, 2^23 units), kept per vertex in
// half the bytes of a FixedPoint; x is kNotSnapped for a vertex outside the view volume.
constexpr std::int32_t kNotSnapped = INT32_MIN;
struct SnappedVertex {
  std::int32_t x, y;
  operator FixedPoint() const { return {x, y}; }
};

// An edge function E(X, Y) = a X + b Y + c over fixed-point positions, positive inside a
// counter-clockwise triangle. `bias` is 0 when a centre exactly on the edge is covered, -1
// otherwise, so that coverage is E + bias >= 0.
struct Edge {
  std::int64_t a, b, c, bias;
};

// An edge function as the raster stage tests it, the tie bias folded into c: a pixel centre is on
// the covered side when a X + b Y + c >= 0 (Edge's c + bias; 8 bytes fewer an edge in a set-up
// record).
struct CoverageEdge {
  std::int64_t a, b, c;
};

// Top-left's GL twin in llvmpipe (MESA.md): a centre on an edge is covered when the edge's inward
// normal n has n.x > 0, or n.x == 0 and n.y > 0 (left and bottom edges in, right and top out).
Edge make_edge(FixedPoint from, FixedPoint to);

// A plane equation over integer pixel coordinates, set up as llvmpipe's triangle setup does
// (lp_state_setup.c, calc_coef4) and evaluated as its fragment shader does (lp_bld_interp.c,
// attribs_update_simple): a(x, y) = fma(dady, y, fma(dadx, x, a0)), with the half-pixel offset
// of the pixel centre folded into a0 (MESA.md, "Interpolation").
template <class T>
struct PlaneT {
  T a0, dadx, dady;
  // Always inlined, so that a caller built with FMA (target_clones) evaluates it with the instruction.
  [[gnu::always_inline]] T at(int x, int y) const { return std::fma(dady, T(y), std::fma(dadx, T(x), a0)); }
};

// Which plane equations a triangle carries beside depth and 1/w (PlaneT): none, those of the
// varyings over w (GLSL smooth: a/w, divided per pixel by the 1/w plane), or of the varyings
// themselves (noperspective).
enum class VaryingPlanes { None, Perspective, Linear };

// A triangle ready for rasterization: counter-clockwise in window space (vertices reordered if
// needed), with its edges and facing, and the plane equations llvmpipe would give it.
template <class T>
struct SetupTriangleT {
  // Leaves the vertices, edges and planes unset: set-up writes them (setup.cpp). A record appended
  // to a vector is value-initialised, and without a constructor of its own that was a zero fill of
  // its 312 bytes first (`rep stos`, a third of the set-up loop's own time on 'tiny', perf).
  SetupTriangleT() {}
  // In a union so that they are not given WindowVertexT's default values either, which was a
  // `rep stos` of their 120 bytes per record (8 % of set-up's time on MetalRoughSpheresNoTextures,
  // perf); WindowVertexT is trivially copyable, and so the record stays.
  union {
    WindowVertexT<T> v[3];
  };
  // Rows [row0, row1) hold the pixel centres of the snapped bounding box (CentreBox), before
  // limiting to the viewport: all the raster stage needs of the snapped vertices besides the edges
  // (the record is written and read once per triangle: 40 bytes fewer than the three positions).
  int row0 = 0, row1 = 0;
  CoverageEdge e[3];
  PlaneT<T> z, oow;        // window depth and 1/w_clip, both screen-linear
  PlaneT<T> varying[6];    // normal xyz, position xyz (VaryingPlanes)
  bool front_facing = true;
  int instance = 0;            // which draw it came from (material and lights)
  std::uint32_t primitive = 0; // its triangle in the mesh: GLSL gl_PrimitiveID of that draw
  std::uint32_t inputs = 0;    // its TriangleInputsT, where its draw has material inputs
};
using SetupTriangle = SetupTriangleT<float>;

// A triangle's material-input varyings (transform.h, InputVaryingsT), beside its record: their
// values at the record's three vertices, and their planes, over w as llvmpipe sets a smooth
// varying up, or linear for a screen-linear model (GLSL noperspective), which the texture LOD
// reads whatever the model (docs/textures.md).
template <class T>
struct TriangleInputsT {
  InputVaryingsT<T> at[3];
  PlaneT<T> plane[kInputVaryings];
};

enum class CullMode { Back, None };

// The rows one thread draws (cpu_renderer.cpp): bands of 2^band_shift rows, those whose index b
// has b % stride == offset, or, where an owner table is given, those of its first `bands` whose
// entry is `offset` (the modulo rule beyond them); stride 1 is every row. Set-up keeps only the
// triangles whose snapped box touches one of them, so that each thread sets up and draws its own
// triangles and no record crosses between cores (a triangle on rows of two threads is set up by
// both).
struct RowShare {
  int band_shift = 0, stride = 1, offset = 0;
  const std::uint8_t* owner = nullptr;  // band -> thread, for bands [0, bands) (band_owners)
  std::int64_t bands = 0;
  // The band of row y; rows below 0 are band 0's (a triangle there is nobody's to draw, and band 0's
  // owner keeps it, as one thread would).
  std::int64_t band(std::int64_t y) const { return std::max<std::int64_t>(y, 0) >> band_shift; }
  bool owns(std::int64_t band) const {
    if (stride == 1) return true;
    return band < bands ? owner[band] == offset : band % stride == offset;
  }
  // Whether rows [y0, y1] (inclusive, y0 <= y1) touch this share.
  bool touches(std::int64_t y0, std::int64_t y1) const {
    if (stride == 1) return true;
    const std::int64_t b0 = band(y0), b1 = band(y1);
    if (owner && b0 < bands) {
      for (std::int64_t b = b0; b <= b1 && b < bands; ++b)
        if (owner[b] == offset) return true;
      if (b1 < bands) return false;
      return touches_by_modulo(bands, b1);
    }
    return touches_by_modulo(b0, b1);
  }
  // Whether this share counts a triangle whose rows start at y0: the owner of its first band, so
  // that every triangle is counted once whatever the number of threads.
  bool counts(std::int64_t y0) const { return owns(band(y0)); }

 private:
  bool touches_by_modulo(std::int64_t b0, std::int64_t b1) const {
    return b1 - b0 + 1 >= stride || b0 + (offset - b0 % stride + stride) % stride <= b1;
  }
};

// The owner of each of `bands` bands for threads whose shares of the rows are `shares` (summing to
// 1): each band goes to the thread furthest behind its share, so that a thread's bands are spread
// over the frame (equal shares deal them out in turn: band b to thread b % threads).
std::vector<std::uint8_t> band_owners(std::int64_t bands, const std::vector<double>& shares);

// Sets triangle (a, b, c) up into `out`: snapped, tested, its edges and the planes `varyings` asks
// for (setup.cpp; instance and primitive left to the caller). Returns false when the triangle is
// dropped: zero snapped area, back-facing under CullMode::Back, or no pixel centre covered.
// `mirrored` flips which winding is front (an instance with a negative determinant). (a, b, c) is
// the order in which llvmpipe receives the triangle: index order, or for a triangle the clipper
// made, (p[i-1], p[i], p[0]) of its polygon (draw_pipe_clip.c, emit_poly).
template <class T>
bool setup_triangle(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c, bool mirrored,
                    CullMode cull, SetupTriangleT<T>& out, VaryingPlanes varyings = VaryingPlanes::None);

// The material inputs of triangle (a, b, c), whose varyings are (ia, ib, ic), as set-up ordered
// its record (`ccw`: the snapped triangle was counter-clockwise as given).
template <class T>
void setup_inputs(const WindowVertexT<T>& a, const WindowVertexT<T>& b, const WindowVertexT<T>& c,
                  const InputVaryingsT<T>& ia, const InputVaryingsT<T>& ib, const InputVaryingsT<T>& ic, bool ccw,
                  VaryingPlanes varyings, TriangleInputsT<T>& out);

// The records of a convex quad that a line or point covers (setup_lines.cpp), snapped by the caller
// to the corners p[0..3] (counter-clockwise or not): its halves (p0, p1, p2) and (p0, p2, p3),
// appended to `out` where they cover a pixel centre of `share`'s rows. The shared diagonal's tie
// rule gives its centres to exactly one half, and every other edge keeps the quad's own rule, so
// the halves cover what the quad covers. Each is front-facing, with the corners' values
// (`corner`, and `corner_inputs` where `inputs` is given) and the planes set up from them, which
// the caller replaces by the primitive's own. Returns how many were appended.
template <class T>
int setup_quad(const FixedPoint (&p)[4], const WindowVertexT<T> (&corner)[4], const InputVaryingsT<T>* corner_inputs,
               VaryingPlanes varyings, VaryingPlanes input_planes, const RowShare& share, std::vector<SetupTriangleT<T>>& out,
               std::vector<TriangleInputsT<T>>* inputs);

// Set-up's wide filter (setup_wide.cpp), for scenes of many small triangles. It makes the tests
// that drop a triangle whatever the thread's share (zero snapped area, a back face under
// CullMode::Back, no pixel centre in its box, none covered in a box of at most four) on
// kFilterBlock triangles at a time, given by `indices` (three a triangle) over a mesh's snapped
// vertices (InstanceVertices::snapped, kNotSnapped outside the view volume), exactly as set-up
// makes them (test_raster.cpp holds them equal).
struct FilterResult {
  // Bit t set where the filter made every one of those tests on triangle t: its vertices are
  // inside the view volume and its extent is below 2^14 units (64 px), so that every value fits
  // its 32-bit lane. Read only where `kept` is set (a block wholly in another thread's bands is
  // not tested further, and its bits are left clear).
  std::uint32_t decided;
  // Bit t clear where triangle t is decided and dropped by one of them, or lies inside the view
  // volume in one of the first 64 bands, one that the share does not own (in_another_band,
  // setup.cpp); set-up runs on the others.
  std::uint32_t kept;
};
constexpr int kFilterBlock = 8;
// The filter's view of a RowShare: bit b of `owned` set where the share owns band b, for the
// first 64 bands (2,048 rows in bands of 32).
struct FilterShare {
  std::uint64_t owned = ~std::uint64_t(0);
  int band_shift = 0;
};
FilterShare filter_share(const RowShare& share);
using SetupFilter = FilterResult (*)(const std::uint32_t* indices, const SnappedVertex* snapped, bool mirrored,
                                     CullMode cull, FilterShare share);
// The filter's build for a SIMD target (simd_target()); none for "scalar", which runs set-up's
// scalar code alone, the specification.
SetupFilter setup_filter_for(const std::string& simd_target);

}  // namespace pcphong
