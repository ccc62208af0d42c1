// The CPU renderer: transform -> clip -> setup -> raster -> interpolate -> shade (cpu/draw.h),
// over the same Scene the Mesa reference draws, in float, or in double as the reference path
// (--precision double: the exact model throughout). Rows are dealt to threads (draw.h), so the
// output is bit-identical across thread counts.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "core/lighting.h"
#include "core/renderer.h"
#include "cpu/draw.h"
#include "cpu/shade_wide.h"
#include "cpu/worker_pool.h"

namespace pcphong {
namespace {

class CpuRenderer final : public Renderer {
 public:
  std::string name() const override { return "cpu"; }

  void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) override {
    if (options.precision == Precision::Double) {
      if (options.model != "exact" && options.model != "plane")
        throw RenderError("--precision double is the exact reference path; it takes --model exact or plane only");
      return render_as<double>(scene, view, options, buffers_double_, frame);
    }
    render_as<float>(scene, view, options, buffers_, frame);
  }

 private:
  // Work below this size runs on the calling thread: starting threads would cost more.
  static constexpr std::size_t kParallelMinimum = 4096;
  // Triangles are set up and drawn in batches of about this many, so that memory stays bounded
  // whatever the scene's size: a set-up triangle is 376 bytes, a batch about 3 MB, which the
  // raster stage finds still in cache.
  static constexpr std::size_t kBatchTriangles = 1 << 13;

  // Whether parallel_chunks splits n items over the workers, or runs them on the calling thread.
  static bool splits(int workers, std::size_t n) { return workers > 1 && n >= kParallelMinimum; }

  // Runs f(worker, begin, end) over [0, n) in `workers` contiguous chunks, in parallel on the pool
  // when splits(workers, n), else as f(0, 0, n); returns after all have run.
  template <class F>
  void parallel_chunks(int workers, std::size_t n, F f) {
    if (!splits(workers, n)) {
      f(0, std::size_t(0), n);
      return;
    }
    pool_.run(workers, [&](int w) {
      f(w, n * std::size_t(w) / std::size_t(workers), n * std::size_t(w + 1) / std::size_t(workers));
    });
  }

  // What a frame fills and the next reuses: re-allocating tens of megabytes per frame cost more in
  // page faults than the rasterization of a scene of small triangles (perf, 'tiny').
  template <class T>
  struct Buffers {
    std::vector<std::vector<SetupTriangleT<T>>> chunks;  // set-up triangles, one buffer per thread
    InstanceVertices<T> vertices;
    BandBins<T> bins;
  };

  // Where a share of set-up triangles lies: chunks[chunk][begin, end).
  struct Share {
    std::size_t chunk, begin, end;
  };

  template <class T>
  void render_as(const Scene& scene, const View& view, const RenderOptions& options, Buffers<T>& buffers, Image& frame) {
    const std::unique_ptr<TwModel> model = make_model(options.model);
    const bool linear = model->screen_linear();
    const EdgeMode edges = linear ? EdgeMode::ScreenLinear : options.exact_edges ? EdgeMode::Exact : EdgeMode::Model;
    const VaryingPlanes varyings = !model->uses_planes() ? VaryingPlanes::None
                                   : linear              ? VaryingPlanes::Linear
                                                         : VaryingPlanes::Perspective;
    const ClipAttributes clip_mode = linear ? ClipAttributes::NoPerspective : ClipAttributes::Smooth;
    const auto start = std::chrono::steady_clock::now();
    const int threads = std::max(1, options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()));

    std::vector<PhongMaterial> materials;
    for (const Instance& inst : scene.instances) materials.push_back(phong_material(scene, scene.meshes[inst.mesh].material));
    const std::vector<EyeLight> lights = eye_lights(scene, view.view);
    const bool ortho = view.resolved.projection == Camera::Projection::Orthographic;
    const bool is_float = std::is_same_v<T, float>;

    frame.resize(view.size.width, view.size.height, options.colour8 ? ColourFormat::Unorm8 : ColourFormat::Float);
    parallel_chunks(threads, frame.pixel_count(), [&](int, std::size_t b, std::size_t e) { frame.clear(b, e); });
    if (options.record_bounds && is_float) frame.error_bound_lsb.assign(frame.pixel_count(), 0.0f);
    if (options.record_primitives) frame.primitive.assign(frame.pixel_count(), PrimitiveId{});
    std::vector<SpanStats> stats(options.span_stats && is_float ? std::size_t(threads) : 0);
    double setup_ms = 0, raster_ms = 0;
    std::size_t rasterized = 0;
    auto since = [](std::chrono::steady_clock::time_point t0) {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };

    // The batch's triangles are binned to bands of rows, which threads take one at a time (draw.h);
    // batch after batch, every pixel sees the scene's triangles in scene order.
    InstanceVertices<T>& vertices = buffers.vertices;
    std::vector<std::vector<SetupTriangleT<T>>>& chunks = buffers.chunks;
    chunks.resize(std::size_t(threads));
    for (auto& c : chunks) c.clear();
    std::vector<Share> shares;  // the batch: in draw order
    std::size_t pending = 0;    // triangles in the batch
    auto draw_batch = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<TriangleRun<T>> runs;
      for (const Share& sh : shares) runs.push_back({chunks[sh.chunk].data() + sh.begin, sh.end - sh.begin});
      const ViewportRect& vp = view.viewport;
      const PixelBox box{std::max(0, vp.x), std::min(frame.width, vp.x + vp.width), std::max(0, vp.y),
                         std::min(frame.height, vp.y + vp.height)};
      bin_triangles(runs, box, buffers.bins);
      std::atomic<int> next_band{0};
      auto work = [&](int worker) {
        const RasterJob<T> job{buffers.bins, materials, lights, ortho, *model, edges, varyings,
                               is_float && (model->needs_sensitivity() || options.record_bounds),
                               stats.empty() ? nullptr : &stats[std::size_t(worker)], box};
        for (int band; (band = next_band.fetch_add(1, std::memory_order_relaxed)) < int(buffers.bins.bands.size());)
          raster_band(job, band, frame);
      };
      pool_.run(pending > 0 ? threads : 1, work);
      rasterized += pending;
      pending = 0;
      shares.clear();
      for (auto& c : chunks) c.clear();
      raster_ms += since(t0);
    };

    for (int i = 0; i < int(scene.instances.size()); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      prepare_instance<T>(scene, view, i, vertices);
      parallel_chunks(threads, vertices.clip.size(),
                      [&](int, std::size_t b, std::size_t e) { transform_vertices<T>(scene, view, b, e, vertices); });
      const std::size_t triangles = scene.meshes[scene.instances[std::size_t(i)].mesh].indices.size() / 3;
      setup_ms += since(t0);
      for (std::size_t first = 0; first < triangles; first += kBatchTriangles) {
        const auto t1 = std::chrono::steady_clock::now();
        const std::size_t count = std::min(kBatchTriangles, triangles - first);
        // Each thread appends a contiguous share of the range to its own buffer; the shares are
        // listed in order and drawn where they lie.
        const std::size_t workers = splits(threads, count) ? std::size_t(threads) : 1;
        std::vector<std::size_t> begins(workers);
        for (std::size_t w = 0; w < workers; ++w) begins[w] = chunks[w].size();
        parallel_chunks(threads, count, [&](int w, std::size_t b, std::size_t e) {
          setup_triangles<T>(scene, view, vertices, first + b, first + e, clip_mode, varyings, chunks[std::size_t(w)]);
        });
        for (std::size_t w = 0; w < workers; ++w) {
          shares.push_back({w, begins[w], chunks[w].size()});
          pending += chunks[w].size() - begins[w];
        }
        setup_ms += since(t1);
        if (pending >= kBatchTriangles) draw_batch();
      }
    }
    draw_batch();
    for (const SpanStats& s : stats) options.span_stats->merge(s);

    const double ms = since(start);
    frame.metadata = {{"renderer", "cpu"}, {"model", model->name()},
                      {"edges", linear ? "screen-linear" : options.exact_edges ? "exact" : "model"},
                      {"precision", is_float ? "float" : "double"},
                      {"colour", options.colour8 ? "rgba8" : "float"}, {"threads", std::to_string(threads)},
                      {"simd", is_float ? simd_target() : "scalar"},
                      {"triangles_rasterized", std::to_string(rasterized)}, {"frame_ms", std::to_string(ms)},
                      {"setup_ms", std::to_string(setup_ms)}, {"raster_ms", std::to_string(raster_ms)}};
  }

  Buffers<float> buffers_;
  Buffers<double> buffers_double_;
  WorkerPool pool_;
};

}  // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

}  // namespace pcphong
