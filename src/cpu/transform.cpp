// Stage 1's loop over an instance's vertices: the vertex shader (transform.h), the viewport
// transform (setup.h), the clip-volume test and the snap of the vertices that pass it.
#include <cmath>
#include <cstdint>
#include <string>

#include "cpu/clip.h"
#include "cpu/draw.h"
#include "cpu/setup.h"
#include "cpu/shade_wide.h"
#include "cpu/transform.h"

namespace pcphong {
namespace {

// Vertices are transformed a block at a time, in two passes. The first computes every field of
// every vertex of the block into arrays of one field each: a loop without branches over
// independent vertices, which GCC builds of vector instructions, one vertex per lane (GCC 12,
// -fopt-info-vec: the baseline, AVX2 and AVX-512 builds below). Each lane performs
// transform_vertex's and to_window's operations in their order, each rounded as the scalar
// instruction rounds it, so every build writes the scalar code's bits (test_wide compares each
// with the scalar functions vertex by vertex). The second pass lays the fields out as window
// vertices. One vertex at a time the loop cost about 180 instructions a vertex, 9 % of a 1080p
// frame of MetalRoughSpheresNoTextures (callgrind).
constexpr int kVertexBlock = 64;

template <class T>
struct VertexBlock {
  T x[kVertexBlock], y[kVertexBlock], z[kVertexBlock], oow[kVertexBlock];
  T normal[3][kVertexBlock], position[3][kVertexBlock];
  std::int32_t snapped_x[kVertexBlock], snapped_y[kVertexBlock];
  std::uint8_t inside[kVertexBlock];
};

template <class T>
[[gnu::always_inline]] inline void transform_block(const DrawMatricesT<T>& m, const ViewportRect& vp,
                                                   const glm::vec3* positions, const glm::vec3* normals, int n,
                                                   VertexBlock<T>& b) {
  for (int i = 0; i < n; ++i) {
    const ClipVertexT<T> clip = transform_vertex(m, positions[i], normals[i]);
    WindowVertexT<T> w;
    to_window(clip, vp, w);
    const Vec4<T>& c = clip.clip;
    const T sx = std::rint(snap_units(w.x)), sy = std::rint(snap_units(w.y));
    // & on purpose, not &&: every side is computed for every lane, without a branch. A vertex in
    // the view volume whose window position does not fit 32 bits (w_clip so small that 1 / w
    // overflows: the fuzzer found x * oow = -inf) goes the clipper's way, as one outside does.
    const T limit = T(1 << 30);
    const bool inside = int(outcode(c) == 0) & int(std::isfinite(c.x + c.y + c.z + c.w)) &
                        int(std::abs(sx) < limit) & int(std::abs(sy) < limit);
    b.x[i] = w.x;
    b.y[i] = w.y;
    b.z[i] = w.z;
    b.oow[i] = w.oow;
    for (int k = 0; k < 3; ++k) {
      b.normal[k][i] = w.normal[k];
      b.position[k][i] = w.position[k];
    }
    b.inside[i] = inside;
    // snap() as a vector instruction can compute it: rounded half to even as llrint rounds, then
    // converted; a vertex inside the view volume lies in the viewport, well within 32 bits, and
    // one outside is not converted (its value may not fit) but marked, x = kNotSnapped (set-up's
    // wide filter reads only these). Rounded for every lane and then chosen, as a vector computes
    // it (a rounding under the condition was not vectorised).
    b.snapped_x[i] = std::int32_t(inside ? sx : T(kNotSnapped));
    b.snapped_y[i] = std::int32_t(inside ? sy : T(0));
  }
}

template <class T>
[[gnu::always_inline]] inline void store_block(const VertexBlock<T>& b, int n, WindowVertexT<T>* window,
                                               std::uint8_t* inside, SnappedVertex* snapped) {
  for (int i = 0; i < n; ++i) {
    WindowVertexT<T>& w = window[i];
    w.x = b.x[i];
    w.y = b.y[i];
    w.z = b.z[i];
    w.oow = b.oow[i];
    for (int k = 0; k < 3; ++k) {
      w.normal[k] = b.normal[k][i];
      w.position[k] = b.position[k][i];
    }
    inside[i] = b.inside[i];
    snapped[i] = {b.snapped_x[i], b.snapped_y[i]};
  }
}

template <class T>
[[gnu::always_inline]] inline void transform_range(const DrawList& list, std::size_t begin, std::size_t end,
                                                   InstanceVertices<T>& v) {
  const MeshArrays& mesh = list.items[std::size_t(v.instance)].mesh;
  VertexBlock<T> block;
  for (std::size_t i = begin; i < end; i += kVertexBlock) {
    const int n = int(std::min<std::size_t>(kVertexBlock, end - i));
    transform_block(v.matrices, list.view.viewport, &mesh.positions[i], &mesh.normals[i], n, block);
    store_block(block, n, &v.window[i], &v.inside[i], &v.snapped[i]);
  }
}

#if defined(__x86_64__)
// The loop built again for wider vectors, chosen when the processor has them: AVX2 with
// fused multiply-add (the viewport's std::fma an instruction, not a call into libm; both round
// once), and AVX-512. Every build writes the same bits.
[[gnu::target("avx2,fma")]] void transform_range_avx2(const DrawList& list, std::size_t begin, std::size_t end,
                                                      InstanceVertices<float>& v) {
  transform_range(list, begin, end, v);
}
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void transform_range_avx512(
    const DrawList& list, std::size_t begin, std::size_t end, InstanceVertices<float>& v) {
  transform_range(list, begin, end, v);
}

#endif

}  // namespace

template <class T>
void transform_vertices(const DrawList& list, std::size_t begin, std::size_t end, InstanceVertices<T>& v) {
#if defined(__x86_64__)
  // The build the shade stage's target names (set_simd_target, PCPHONG_SIMD): the processor has
  // what that target needs, and forcing a target (tests, bench) forces this loop's build too.
  if constexpr (std::is_same_v<T, float>) {
    const std::string target = simd_target();
    if (target == "avx3") return transform_range_avx512(list, begin, end, v);
    if (target == "avx2") return transform_range_avx2(list, begin, end, v);
  }
#endif
  transform_range(list, begin, end, v);
}

template <class T>
void prepare_instance(const DrawList& list, int instance_index, InstanceVertices<T>& out) {
  const DrawItem& item = list.items[std::size_t(instance_index)];
  const MeshArrays& mesh = item.mesh;
  out.instance = instance_index;
  out.matrices = item_matrices<T>(list, item);
  out.cull = item.material.double_sided ? CullMode::None : CullMode::Back;
  out.window.resize(mesh.positions.size());
  out.inside.resize(mesh.positions.size());
  out.snapped.resize(mesh.positions.size());
  out.lit = false;
}

template void prepare_instance(const DrawList&, int, InstanceVertices<float>&);
template void prepare_instance(const DrawList&, int, InstanceVertices<double>&);
template void transform_vertices(const DrawList&, std::size_t, std::size_t, InstanceVertices<float>&);
template void transform_vertices(const DrawList&, std::size_t, std::size_t, InstanceVertices<double>&);

}  // namespace pcphong
