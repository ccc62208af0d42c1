// The CPU pipeline's two passes over a draw, templated on the scalar type: setup (transform ->
// clip -> setup for every triangle of an instance) and raster (spans -> t_w -> shade for the rows
// one thread owns). cpu_renderer.cpp runs them; float is the renderer, double the reference path.
#pragma once
#include <vector>

#include "core/image.h"
#include "core/lighting.h"
#include "core/scene.h"
#include "core/view.h"
#include "cpu/clip.h"
#include "cpu/models/tw_model.h"
#include "cpu/raster.h"
#include "cpu/setup.h"
#include "cpu/span_stats.h"

namespace pcphong {

// Transforms, clips and sets up every triangle of one instance, appending the survivors in the
// order llvmpipe draws them, each with the plane equations `varyings` asks for.
template <class T>
void setup_instance(const Scene& scene, const View& view, int instance_index, ClipAttributes clip_mode,
                    VaryingPlanes varyings, std::vector<SetupTriangleT<T>>& out);

// Rows are dealt to threads in interleaved bands of kBandRows; a thread draws only its own rows,
// and every thread walks the triangles in scene order, so each pixel sees the same sequence
// whatever the thread count.
constexpr int kBandRows = 16;
struct RowOwner {
  int worker = 0, workers = 1;
  bool owns(int y) const { return (y / kBandRows) % workers == worker; }
};

template <class T>
struct RasterJob {
  const std::vector<SetupTriangleT<T>>& tris;
  const std::vector<PhongMaterial>& materials;  // per instance
  const std::vector<EyeLight>& lights;
  bool ortho;
  const TwModel& model;  // float only; the double path is the exact formula
  EdgeMode edges;
  VaryingPlanes varyings;  // None: varyings from t_w along the span; else from the triangle's planes
  bool sensitivity;  // computed per span for the model or for the bounds (float only)
  SpanStats* stats;  // per thread, may be null
  ViewportRect viewport;
};

template <class T>
void raster_rows(const RasterJob<T>& job, RowOwner owner, Image& frame);

}  // namespace pcphong
