// The CPU renderer: transform -> clip -> setup -> raster -> interpolate -> shade (cpu/draw.h),
// over the same Scene the Mesa reference draws, in float, or in double as the reference path
// (--precision double: the exact model throughout). Rows are dealt to threads (draw.h), so the
// output is bit-identical across thread counts.
#include <algorithm>
#include <chrono>
#include <thread>

#include "core/lighting.h"
#include "core/renderer.h"
#include "cpu/draw.h"

namespace pcphong {
namespace {

class CpuRenderer final : public Renderer {
 public:
  std::string name() const override { return "cpu"; }

  Image render(const Scene& scene, const View& view, const RenderOptions& options) override {
    if (options.precision == Precision::Double) {
      if (options.model != "exact" && options.model != "plane")
        throw RenderError("--precision double is the exact reference path; it takes --model exact or plane only");
      return render_as<double>(scene, view, options, triangles_double_);
    }
    return render_as<float>(scene, view, options, triangles_);
  }

 private:
  template <class T>
  Image render_as(const Scene& scene, const View& view, const RenderOptions& options, std::vector<SetupTriangleT<T>>& tris) {
    const std::unique_ptr<TwModel> model = make_model(options.model);
    const bool linear = model->screen_linear();
    const EdgeMode edges = linear ? EdgeMode::ScreenLinear : options.exact_edges ? EdgeMode::Exact : EdgeMode::Model;
    const VaryingPlanes varyings = !model->uses_planes() ? VaryingPlanes::None
                                   : linear              ? VaryingPlanes::Linear
                                                         : VaryingPlanes::Perspective;
    const auto start = std::chrono::steady_clock::now();

    // The triangle buffer is kept across renders: re-allocating tens of megabytes per frame cost
    // more in page faults than the rasterization of a scene of small triangles (perf, 'tiny').
    tris.clear();
    std::size_t upper = 0;  // triangles before culling; clipping rarely adds more
    for (const Instance& inst : scene.instances) upper += scene.meshes[inst.mesh].indices.size() / 3;
    tris.reserve(upper);
    std::vector<PhongMaterial> materials;
    for (int i = 0; i < int(scene.instances.size()); ++i) {
      materials.push_back(phong_material(scene, scene.meshes[scene.instances[i].mesh].material));
      setup_instance<T>(scene, view, i, linear ? ClipAttributes::NoPerspective : ClipAttributes::Smooth, varyings, tris);
    }
    const std::vector<EyeLight> lights = eye_lights(scene, view.view);
    const bool ortho = view.resolved.projection == Camera::Projection::Orthographic;
    const bool is_float = std::is_same_v<T, float>;

    Image frame(view.size.width, view.size.height);
    if (options.record_bounds && is_float) frame.error_bound_lsb.assign(frame.pixel_count(), 0.0f);
    if (options.record_primitives) frame.primitive.assign(frame.pixel_count(), PrimitiveId{});
    const int threads = std::max(1, options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()));
    std::vector<SpanStats> stats(options.span_stats && is_float ? std::size_t(threads) : 0);
    auto work = [&](int worker) {
      const RasterJob<T> job{tris, materials, lights, ortho, *model, edges, varyings,
                             is_float && (model->needs_sensitivity() || options.record_bounds),
                             stats.empty() ? nullptr : &stats[std::size_t(worker)], view.viewport};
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
                      {"precision", is_float ? "float" : "double"}, {"threads", std::to_string(threads)},
                      {"triangles_rasterized", std::to_string(tris.size())}, {"frame_ms", std::to_string(ms)}};
    return frame;
  }

  std::vector<SetupTriangle> triangles_;
  std::vector<SetupTriangleT<double>> triangles_double_;
};

}  // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

}  // namespace pcphong
