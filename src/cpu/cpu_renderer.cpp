// The CPU renderer: transform -> clip -> setup -> raster -> interpolate -> shade (cpu/draw.h),
// over the same Scene the Mesa reference draws (resolved to a DrawList), in float, or in double as
// the reference path (--precision double: the exact model throughout). Bands of rows are dealt to
// threads (draw.h), so the output is bit-identical across thread counts.
#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "core/lighting.h"
#include "cpu/draw.h"
#include "cpu/shade_wide.h"
#include "cpu/worker_pool.h"

namespace pcphong {

class CpuRenderer::Pipeline {
 public:
  void render(const DrawList& list, const RenderOptions& options, Image& frame) {
    if (options.precision == Precision::Double) {
      if (options.model != "exact" && options.model != "plane")
        throw RenderError("--precision double is the exact reference path; it takes --model exact or plane only");
      return render_as<double>(list, options, buffers_double_, frame);
    }
    render_as<float>(list, options, buffers_, frame);
  }

 private:
  // Work below this size runs on the calling thread: starting threads would cost more. A triangle's
  // set-up takes about 0.18 us (Suzanne, 3,936 in 0.71 ms), so 1,024 are ~180 us of work, where a
  // worker still spinning from the previous step (worker_pool.cpp) starts at once.
  static constexpr std::size_t kParallelMinimum = 1024;
  // Triangles are set up and drawn in batches of about this many, so that memory stays bounded
  // whatever the scene's size: a set-up triangle is 312 bytes, a batch about 2.5 MB, which the
  // raster stage finds still in cache.
  static constexpr std::size_t kBatchTriangles = 1 << 13;

  // Work split over threads is cut into this many pieces per thread, which the threads take one at a
  // time, each its own block of them first (PieceQueue, worker_pool.h): at times one of this VM's
  // cores runs well behind the other (taskset, one thread, 'tiny': 26.5 ms on cpu0 and 36 ms on
  // cpu1; equal half an hour later), and halves fixed in advance made the slower core's half the
  // whole step's time.
  static constexpr int kPiecesPerThread = 4;

  // Whether parallel_pieces splits n items over the workers, or runs them on the calling thread.
  static bool splits(int workers, std::size_t n) { return workers > 1 && n >= kParallelMinimum; }
  static std::size_t piece_count(int workers, std::size_t n) {
    return splits(workers, n) ? std::size_t(workers) * kPiecesPerThread : 1;
  }

  // Runs f(piece, begin, end) for the piece_count(workers, n) contiguous pieces of [0, n), in
  // parallel on the pool when splits(workers, n) (each thread takes pieces from a PieceQueue),
  // else as f(0, 0, n); returns after all have run. What a piece does must not depend on which
  // thread runs it.
  template <class F>
  void parallel_pieces(int workers, std::size_t n, F f) {
    const std::size_t pieces = piece_count(workers, n);
    if (pieces == 1) {
      f(std::size_t(0), std::size_t(0), n);
      return;
    }
    PieceQueue queue(pieces, workers);
    pool_.run(workers, [&](int worker) {
      for (std::size_t p; queue.next(worker, p);) f(p, n * p / pieces, n * (p + 1) / pieces);
    });
  }

  // One piece's set-up triangles, on cache lines of its own: the vectors' end pointers, which every
  // appended triangle writes, sat side by side on one line that both threads wrote.
  template <class T>
  struct alignas(64) SetupBuffer : std::vector<SetupTriangleT<T>> {};

  // What a frame fills and the next reuses: re-allocating tens of megabytes per frame cost more in
  // page faults than the rasterization of a scene of small triangles (perf, 'tiny').
  template <class T>
  struct Buffers {
    std::vector<SetupBuffer<T>> chunks;         // set-up triangles, one buffer per piece (parallel_pieces)
    std::vector<InstanceVertices<T>> vertices;  // of the instances set up together
    BandBins<T> bins;
  };

  // Where a share of set-up triangles lies: chunks[chunk][begin, end).
  struct Share {
    std::size_t chunk, begin, end;
  };

  // One frame's settings and progress, shared by its steps below.
  template <class T>
  struct FrameState {
    const DrawList& list;
    const RenderOptions& options;
    Buffers<T>& buffers;
    Image& frame;
    std::unique_ptr<TwModel> model;
    EdgeMode edges;
    VaryingPlanes varyings;
    InlineTw inline_tw;  // the t_w the shade stage computes itself (RasterJob::inline_tw)
    ClipAttributes clip_mode;
    int threads;
    std::vector<SpanStats> stats;  // per thread, when asked for
    std::vector<Share> shares;     // the batch, in draw order
    std::size_t pending = 0;       // triangles in the batch
    bool cleared = false;          // the first batch clears each band it draws
    std::size_t rasterized = 0;
    double setup_ms = 0, raster_ms = 0;
  };

  static double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  template <class T>
  void render_as(const DrawList& list, const RenderOptions& options, Buffers<T>& buffers, Image& frame) {
    const auto start = std::chrono::steady_clock::now();
    FrameState<T> f = begin_frame(list, options, buffers, frame);
    const int instances = int(list.items.size());
    for (int first = 0, last = 0; first < instances; first = last) {
      // Instances are set up together, up to a batch of triangles (or one larger instance alone), so
      // that a scene of many small instances shares its set-up out too ('spheres': 20 of ~960).
      std::size_t triangles = triangle_count(list, last++);
      while (last < instances && triangles + triangle_count(list, last) <= kBatchTriangles)
        triangles += triangle_count(list, last++);
      set_up_instances(f, first, last);
    }
    draw_batch(f);
    for (const SpanStats& s : f.stats) options.span_stats->merge(s);
    const bool is_float = std::is_same_v<T, float>;
    frame.metadata = {{"renderer", "cpu"}, {"model", f.model->name()},
                      {"edges", f.edges == EdgeMode::ScreenLinear ? "screen-linear" : options.exact_edges ? "exact" : "model"},
                      {"precision", is_float ? "float" : "double"},
                      {"colour", options.colour8 ? "rgba8" : "float"}, {"threads", std::to_string(f.threads)},
                      {"simd", is_float ? simd_target() : "scalar"},
                      {"triangles_rasterized", std::to_string(f.rasterized)}, {"frame_ms", std::to_string(ms_since(start))},
                      {"setup_ms", std::to_string(f.setup_ms)}, {"raster_ms", std::to_string(f.raster_ms)}};
  }

  // The frame's settings, and the framebuffer sized; it is cleared band by band as the first batch
  // draws each band (draw_batch), so that a band's pixels are touched once, in cache, not in a
  // separate pass over the whole frame first.
  template <class T>
  FrameState<T> begin_frame(const DrawList& list, const RenderOptions& options, Buffers<T>& buffers, Image& frame) {
    std::unique_ptr<TwModel> model = make_model(options.model);
    const bool linear = model->screen_linear(), is_float = std::is_same_v<T, float>;
    const EdgeMode edges = linear ? EdgeMode::ScreenLinear : options.exact_edges ? EdgeMode::Exact : EdgeMode::Model;
    const VaryingPlanes varyings = !model->uses_planes() ? VaryingPlanes::None
                                   : linear              ? VaryingPlanes::Linear
                                                         : VaryingPlanes::Perspective;
    const int threads = std::max(1, options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency()));
    const bool stats = options.span_stats && is_float;
    // Without statistics or bounds, nothing but the shade stage reads t_w: a model whose t_w is a
    // formula the shade stage knows (exact, screen-linear, a span's polynomial) is not asked to
    // fill an array, and its t_w is computed there per pixel, a vector at a time (InlineTw).
    const InlineTw inline_tw = is_float && !options.record_bounds && !stats ? model->inline_tw() : InlineTw::None;
    FrameState<T> f{list, options, buffers, frame, std::move(model), edges, varyings, inline_tw,
                    linear ? ClipAttributes::NoPerspective : ClipAttributes::Smooth, threads,
                    std::vector<SpanStats>(stats ? std::size_t(threads) : 0), {}};
    frame.resize(list.view.size.width, list.view.size.height, options.colour8 ? ColourFormat::Unorm8 : ColourFormat::Float);
    if (options.record_bounds && is_float) frame.error_bound_lsb.assign(frame.pixel_count(), 0.0f);
    if (options.record_primitives) frame.primitive.assign(frame.pixel_count(), PrimitiveId{});
    buffers.chunks.resize(std::size_t(threads) * kPiecesPerThread);
    staging_.resize(std::size_t(threads));
    const WideDraw draw{varyings, inline_tw, (options.record_bounds && is_float) || options.record_primitives,
                        list.orthographic};
    for (ShadeStaging& s : staging_) {  // nothing held over from a frame that stopped short; the kernel, once per draw
      s.count = s.from_triangle = 0;
      s.triangle = nullptr;
      set_wide_kernels(s, draw);
    }
    for (auto& c : buffers.chunks) c.clear();
    return f;
  }

  static std::size_t triangle_count(const DrawList& list, int i) { return list.items[std::size_t(i)].mesh.indices.size() / 3; }

  // Calls f(k, b, e) for the part in each list k of [begin, end) of lists laid end to end, list k
  // starting at starts[k] (starts.back(): the total).
  template <class F>
  static void for_each_part(const std::vector<std::size_t>& starts, std::size_t begin, std::size_t end, F f) {
    for (std::size_t k = 0; k + 1 < starts.size() && begin < end; ++k) {
      const std::size_t b = std::max(begin, starts[k]), e = std::min(end, starts[k + 1]);
      if (b < e) f(k, b - starts[k], e - starts[k]);
    }
  }

  // Transforms the vertices of instances [first, last) and sets their triangles up, batch by batch;
  // the threads take contiguous pieces of the instances' vertices, then of a batch of their
  // triangles laid end to end, each piece appending to its own buffer, and the pieces are listed in
  // order.
  template <class T>
  void set_up_instances(FrameState<T>& f, int first, int last) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<InstanceVertices<T>>& vertices = f.buffers.vertices;
    std::vector<SetupBuffer<T>>& chunks = f.buffers.chunks;
    vertices.resize(std::size_t(last - first));
    std::vector<std::size_t> vertex_starts{0}, triangle_starts{0};
    for (int i = first; i < last; ++i) {
      InstanceVertices<T>& v = vertices[std::size_t(i - first)];
      prepare_instance<T>(f.list, i, v);
      vertex_starts.push_back(vertex_starts.back() + v.window.size());
      triangle_starts.push_back(triangle_starts.back() + triangle_count(f.list, i));
    }
    parallel_pieces(f.threads, vertex_starts.back(), [&](std::size_t, std::size_t b, std::size_t e) {
      for_each_part(vertex_starts, b, e, [&](std::size_t k, std::size_t vb, std::size_t ve) {
        transform_vertices<T>(f.list, vb, ve, vertices[k]);
      });
    });
    f.setup_ms += ms_since(t0);
    const std::size_t triangles = triangle_starts.back();
    for (std::size_t from = 0; from < triangles; from += kBatchTriangles) {
      const auto t1 = std::chrono::steady_clock::now();
      const std::size_t count = std::min(kBatchTriangles, triangles - from);
      const std::size_t pieces = piece_count(f.threads, count);
      std::vector<std::size_t> begins(pieces);
      for (std::size_t p = 0; p < pieces; ++p) begins[p] = chunks[p].size();
      parallel_pieces(f.threads, count, [&](std::size_t p, std::size_t b, std::size_t e) {
        for_each_part(triangle_starts, from + b, from + e, [&](std::size_t k, std::size_t tb, std::size_t te) {
          setup_triangles<T>(f.list, vertices[k], tb, te, f.clip_mode, f.varyings, chunks[p]);
        });
      });
      for (std::size_t p = 0; p < pieces; ++p) {  // in piece order, which is draw order
        f.shares.push_back({p, begins[p], chunks[p].size()});
        f.pending += chunks[p].size() - begins[p];
      }
      f.setup_ms += ms_since(t1);
      if (f.pending >= kBatchTriangles) draw_batch(f);
    }
  }

  // Draws the batch: its triangles binned to bands of rows, which the threads take one at a time
  // (draw.h); batch after batch, every pixel sees the scene's triangles in scene order.
  template <class T>
  void draw_batch(FrameState<T>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<SetupBuffer<T>>& chunks = f.buffers.chunks;
    std::vector<TriangleRun<T>> runs;
    for (const Share& sh : f.shares) runs.push_back({chunks[sh.chunk].data() + sh.begin, sh.end - sh.begin});
    const ViewportRect& vp = f.list.view.viewport;
    const PixelBox box{std::max(0, vp.x), std::min(f.frame.width, vp.x + vp.width), std::max(0, vp.y),
                       std::min(f.frame.height, vp.y + vp.height)};
    bin_triangles(runs, box, f.buffers.bins);
    const bool clear = !f.cleared;
    if (clear) {  // rows above the last band (a viewport below the top of the frame)
      const std::size_t banded = std::min(f.buffers.bins.bands.size() * kBandRows, std::size_t(f.frame.height));
      f.frame.clear(f.frame.index(0, int(banded)), f.frame.pixel_count());
      f.cleared = true;
    }
    const bool is_float = std::is_same_v<T, float>;
    const bool sensitivity = is_float && (f.model->needs_sensitivity() || f.options.record_bounds);
    PieceQueue bands(f.buffers.bins.bands.size(), f.threads);
    pool_.run(f.pending > 0 ? f.threads : 1, [&](int worker) {
      const RasterJob<T> job{f.buffers.bins, f.list.items, f.list.lights, f.list.orthographic, *f.model, f.edges, f.varyings, sensitivity,
                             f.inline_tw, f.stats.empty() ? nullptr : &f.stats[std::size_t(worker)], box,
                             std::is_same_v<T, float> ? &staging_[std::size_t(worker)] : nullptr, clear};
      for (std::size_t band; bands.next(worker, band);) raster_band(job, int(band), f.frame);
    });
    f.rasterized += f.pending;
    f.pending = 0;
    f.shares.clear();
    for (auto& c : chunks) c.clear();
    f.raster_ms += ms_since(t0);
  }

  Buffers<float> buffers_;
  Buffers<double> buffers_double_;
  std::vector<ShadeStaging> staging_;  // one per worker
  WorkerPool pool_;
};

CpuRenderer::CpuRenderer() : pipeline_(std::make_unique<Pipeline>()) {}
CpuRenderer::~CpuRenderer() = default;

void CpuRenderer::render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) {
  pipeline_->render(draw_list(scene, view), options, frame);
}

void CpuRenderer::render_list(const DrawList& list, const RenderOptions& options, Image& frame) {
  pipeline_->render(list, options, frame);
}

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

}  // namespace pcphong
