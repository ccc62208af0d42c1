// The CPU renderer: transform -> clip -> setup -> raster -> interpolate -> shade, over the same
// Scene the Mesa reference draws. Rows are split into bands, one thread each; every band walks
// the triangles in scene order, so each pixel sees the same sequence whatever the thread count
// and the output is bit-identical across thread counts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/lighting.h"
#include "core/renderer.h"
#include "cpu/clip.h"
#include "cpu/models/tw_model.h"
#include "cpu/raster.h"
#include "cpu/setup.h"
#include "cpu/sensitivity.h"
#include "cpu/shade.h"
#include "cpu/span_stats.h"
#include "cpu/transform.h"

namespace pcphong {
namespace {

// Transform, clip and set up every triangle of one instance, appending the survivors.
void setup_instance(const Scene& scene, const View& view, int instance_index, ClipAttributes clip_mode,
                    std::vector<SetupTriangle>& out) {
  const Instance& inst = scene.instances[instance_index];
  const Mesh& mesh = scene.meshes[inst.mesh];
  const DrawMatrices d = draw_matrices(view, inst);
  const PhongMaterial m = phong_material(scene, mesh.material);
  const CullMode cull = m.double_sided ? CullMode::None : CullMode::Back;
  const int w = view.size.width, h = view.size.height;
  std::vector<ClipVertex> clip(mesh.positions.size());
  std::vector<WindowVertex> window(mesh.positions.size());
  for (std::size_t i = 0; i < clip.size(); ++i) {
    clip[i] = transform_vertex(d, mesh.positions[i], mesh.normals[i]);
    window[i] = to_window(clip[i], w, h);
  }
  SetupTriangle t;
  t.instance = instance_index;
  ClipPolygon poly;
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const std::uint32_t i0 = mesh.indices[k], i1 = mesh.indices[k + 1], i2 = mesh.indices[k + 2];
    const unsigned codes = outcode(clip[i0].clip) | outcode(clip[i1].clip) | outcode(clip[i2].clip);
    const bool finite = std::isfinite(clip[i0].clip.x + clip[i0].clip.y + clip[i0].clip.z + clip[i0].clip.w) &&
                        std::isfinite(clip[i1].clip.x + clip[i1].clip.y + clip[i1].clip.z + clip[i1].clip.w) &&
                        std::isfinite(clip[i2].clip.x + clip[i2].clip.y + clip[i2].clip.z + clip[i2].clip.w);
    if (codes == 0 && finite) {
      if (setup_triangle(window[i0], window[i1], window[i2], d.mirrored, cull, t)) out.push_back(t);
      continue;
    }
    if (!clip_triangle(clip[i0], clip[i1], clip[i2], clip_mode, poly)) continue;
    WindowVertex fan[ClipPolygon::kCapacity];
    for (int j = 0; j < poly.count; ++j) fan[j] = to_window(poly.v[j], w, h);
    for (int j = 2; j < poly.count; ++j)
      if (setup_triangle(fan[0], fan[j - 1], fan[j], d.mirrored, cull, t)) out.push_back(t);
  }
}

// Rows are dealt to threads in interleaved bands of kBandRows; a thread draws only its own rows.
constexpr int kBandRows = 16;

struct RowOwner {
  int worker, workers;
  bool owns(int y) const { return (y / kBandRows) % workers == worker; }
};

struct RasterJob {
  const std::vector<SetupTriangle>& tris;
  const std::vector<PhongMaterial>& materials;
  const std::vector<EyeLight>& lights;
  bool ortho;
  const TwModel& model;
  EdgeMode edges;
  bool sensitivity;  // computed per span for the model or for the bounds
  SpanStats* stats;  // per thread, may be null
};

void raster_rows(const RasterJob& job, RowOwner owner, Image& frame) {
  const auto& [tris, materials, lights, ortho, model, edges, sensitivity, stats] = job;
  const bool bounds = !frame.error_bound_lsb.empty();
  std::vector<float> tw(std::size_t(frame.width) + 1);
  for (const SetupTriangle& t : tris) {
    const RowRange rows = covered_rows(t, frame.height);
    if (rows.y0 >= rows.y1) continue;
    const EdgeWalk walk = make_edge_walk(t);
    if (walk.degenerate) continue;
    const ShadeContext ctx{&materials[t.instance], &lights, ortho,
                           materials[t.instance].double_sided && !t.front_facing};
    for (int y = rows.y0; y < rows.y1; ++y) {
      if (!owner.owns(y)) continue;
      const PixelRange px = covered_range(t, y, frame.width);
      if (px.x0 >= px.x1) continue;
      SpanEnd a, b;
      span_ends(walk, float(y) + 0.5f, edges, model, a, b);
      SpanParams span = span_params(a, b, px.x0, px.x1);
      if (sensitivity) span.sensitivity = colour_sensitivity(a, b, *ctx.material, lights, ortho);
      const FillResult used = model.fill(span, tw.data());
      const float bound = bounds ? float(std::min(255.0, used.tw_error_bound * span.sensitivity)) : 0.0f;
      shade_span(ctx, a, b, span, tw.data(), px.x0, y, bound, frame);
      if (stats) {
        const double h = span_h(span);
        stats->h.push_back(float(h >= 1.0 ? h : 1.0 / h));
        stats->pixels.push_back(span.count);
        ++stats->kernel_spans[std::size_t(used.kernel)];
        stats->kernel_pixels[std::size_t(used.kernel)] += std::size_t(span.count);
      }
    }
  }
}

class CpuRenderer final : public Renderer {
 public:
  std::string name() const override { return "cpu"; }

  Image render(const Scene& scene, const View& view, const RenderOptions& options) override {
    const std::unique_ptr<TwModel> model = make_model(options.model);
    const bool linear = model->screen_linear();
    const EdgeMode edges = linear ? EdgeMode::ScreenLinear : options.exact_edges ? EdgeMode::Exact : EdgeMode::Model;
    const auto start = std::chrono::steady_clock::now();

    // The triangle buffer is kept across renders: re-allocating tens of megabytes per frame cost
    // more in page faults than the rasterization of a scene of small triangles (perf, 'tiny').
    std::vector<SetupTriangle>& tris = triangles_;
    tris.clear();
    std::size_t upper = 0;  // triangles before culling; clipping rarely adds more
    for (const Instance& inst : scene.instances) upper += scene.meshes[inst.mesh].indices.size() / 3;
    tris.reserve(upper);
    std::vector<PhongMaterial> materials;
    for (int i = 0; i < int(scene.instances.size()); ++i) {
      materials.push_back(phong_material(scene, scene.meshes[scene.instances[i].mesh].material));
      setup_instance(scene, view, i, linear ? ClipAttributes::NoPerspective : ClipAttributes::Smooth, tris);
    }
    const std::vector<EyeLight> lights = eye_lights(scene, view.view);
    const bool ortho = view.resolved.projection == Camera::Projection::Orthographic;

    Image frame(view.size.width, view.size.height);
    if (options.record_bounds) frame.error_bound_lsb.assign(frame.pixel_count(), 0.0f);
    const int threads = std::max(1, options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()));
    std::vector<SpanStats> stats(options.span_stats ? std::size_t(threads) : 0);
    auto work = [&](int worker) {
      const RasterJob job{tris, materials, lights, ortho, *model, edges, model->needs_sensitivity() || options.record_bounds,
                          stats.empty() ? nullptr : &stats[std::size_t(worker)]};
      raster_rows(job, {worker, threads}, frame);
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work, i);
    work(0);
    for (std::thread& th : pool) th.join();
    for (const SpanStats& s : stats) options.span_stats->merge(s);

    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    frame.metadata = {{"renderer", "cpu"}, {"model", model->name()},
                      {"edges", linear ? "screen-linear" : options.exact_edges ? "exact" : "model"},
                      {"precision", "float"}, {"threads", std::to_string(threads)},
                      {"triangles_rasterized", std::to_string(tris.size())}, {"frame_ms", std::to_string(ms)}};
    return frame;
  }

 private:
  std::vector<SetupTriangle> triangles_;
};

}  // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

}  // namespace pcphong
