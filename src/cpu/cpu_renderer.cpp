// The CPU renderer: transform -> clip -> setup -> raster -> interpolate -> shade (cpu/draw.h),
// over the same Scene the Mesa reference draws (resolved to a DrawList), in float, or in double as
// the reference path (--precision double: the exact model throughout). Each thread draws its own
// bands of rows (or, in a frame of few triangles, each band it claims next), all of the frame's
// triangles that touch them in scene order (draw.h), so the output is bit-identical across thread
// counts.
#include "cpu/cpu_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "core/lighting.h"
#include "cpu/draw.h"
#include "cpu/shade_wide.h"
#include "cpu/vertex_lighting.h"
#include "cpu/worker_pool.h"

namespace pcphong {

class CpuRenderer::Pipeline {
 public:
  // Fixed shares of a given thread count (fix_band_shares, cpu_renderer.h).
  void fix_band_shares(const std::vector<double>& shares) {
    shares_ = shares;
    fixed_shares_ = true;
  }

  void render(const DrawList& list, const RenderOptions& options, Image& frame) {
    if (options.precision == Precision::Double) {
      if (options.model != "exact" && options.model != "plane")
        throw RenderError("--precision double is the exact reference path; it takes --model exact or plane only");
      return render_as<double>(list, options, buffers_double_, frame);
    }
    render_as<float>(list, options, buffers_, frame);
  }

 private:
  // Instances are transformed together up to about this many triangles (or one larger instance
  // alone), so that their vertices are still in cache when their triangles are set up.
  static constexpr std::size_t kStepTriangles = 1 << 13;
  // A thread sets up this many of an instance's triangles at a time, and draws what it set up once
  // kDrawAt records wait (a record is 312 bytes: 0.6 MB, which the raster stage finds in its core's
  // cache), so memory stays bounded whatever the scene's size. 2^11 against 2^12 and 2^13: the
  // same on one thread, MetalRoughSpheresNoTextures 2 % faster on two (BM_Frame, 2026-12-17).
  static constexpr std::size_t kSetupPiece = 1 << 10;
  static constexpr std::size_t kDrawAt = 1 << 11;
  // A frame of fewer triangles is queued (begin_frame): each thread sets all of them up, and draws
  // once, at the frame's end, the bands it claims.
  static constexpr std::size_t kQueuedBelow = 1 << 11;

  // A thread's own: the triangles it set up and has not drawn yet, their bins, and its progress.
  // Nothing here is written by another thread, and on its own cache lines (records set up on one
  // core and drawn on the other made two threads' set-up twice as slow as one's, README).
  template <class T>
  struct alignas(64) Worker {
    std::vector<InstanceVertices<T>> vertices;  // of the instances it transformed together
    std::vector<SetupTriangleT<T>> records;
    std::vector<TriangleInputsT<T>> inputs;  // of the records whose draws have material inputs
    BandBins<T> bins;
    bool cleared = false;     // its bands are cleared (by its first draw, each just before it is drawn)
    std::size_t counted = 0;  // triangles drawn that it counts (RowShare::counts)
    double setup_ms = 0, raster_ms = 0;
    double transform_ms = 0;  // the part of setup_ms that transformed vertices
    double start_ms = 0;  // when it started on the frame, from the frame's start (a pool thread wakes late)
  };

  // What a frame fills and the next reuses: re-allocating tens of megabytes per frame cost more in
  // page faults than the rasterization of a scene of small triangles (perf, 'tiny').
  template <class T>
  struct Buffers {
    std::vector<Worker<T>> workers;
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
    bool queued;                   // every thread sets up every triangle and claims bands in turn
    PixelBox box;                  // the viewport within the frame
    std::vector<SpanStats> stats;  // per thread, when asked for
  };

  static double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  // Worker w's rows: the kBandRows-row bands the owner table gives it (band_owners, setup.h),
  // spread over the frame so that a scene's triangles and pixels fall on the threads in proportion
  // wherever they lie on screen.
  // With queued bands, every row.
  template <class T>
  RowShare row_share(const FrameState<T>& f, int worker) const {
    if (f.queued) return {};
    return {kBandShift, f.threads, worker, owners_.data(), std::int64_t(owners_.size())};
  }

  // The threads' shares of the bands for the next frame, from this frame's times. On this VM one
  // vCPU can run a thread for a while at two thirds of the other's pace (tiny, two threads, in
  // bench: 17 ms on one, 20 ms on the other at equal shares, frame after frame), and a static split
  // waits for the slower; and a pool thread woken for the frame starts on it 0.02-0.11 ms after the
  // calling thread (Suzanne at 1080p, 2.9 ms frames, in bench, 2026-12-19). Thread i, which started
  // at s_i and ran at v_i = share_i / work_i, finishes with the others at T when its share is
  // v_i (T - s_i), T = (1 + sum v_i s_i) / sum v_i; each share moves halfway to that one, within
  // [1/2, 3/2] of an equal share. The image is the same whatever the shares (draw.h).
  void rebalance(const std::vector<double>& start_ms, const std::vector<double>& work_ms) {
    const std::size_t n = work_ms.size();
    if (fixed_shares_ || n < 2 || *std::max_element(work_ms.begin(), work_ms.end()) < kRebalanceMs) return;
    std::vector<double> speed(n);
    double speeds = 0, started = 1;
    for (std::size_t i = 0; i < n; ++i) {
      speeds += speed[i] = shares_[i] / std::max(work_ms[i], 1e-3);
      started += speed[i] * start_ms[i];
    }
    const double together = started / speeds;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double even = 1.0 / double(n);
      shares_[i] = std::clamp(0.5 * shares_[i] + 0.5 * speed[i] * (together - start_ms[i]), 0.5 * even, 1.5 * even);
      sum += shares_[i];
    }
    for (double& s : shares_) s /= sum;
  }
  // Frames shorter than this on every thread leave the shares as they are (timer noise).
  static constexpr double kRebalanceMs = 0.5;

  template <class T>
  void render_as(const DrawList& list, const RenderOptions& options, Buffers<T>& buffers, Image& frame) {
    const auto start = std::chrono::steady_clock::now();
    FrameState<T> f = begin_frame(list, options, buffers, frame);
    // Every thread draws the whole frame's triangles on its own rows, from the first instance to
    // the last, and meets the others only at the end.
    pool_.run(f.threads, [&](int worker) {
      buffers.workers[std::size_t(worker)].start_ms = ms_since(start);
      const int instances = int(list.items.size());
      for (int first = 0, last = 0; first < instances; first = last) {
        std::size_t triangles = triangle_count(list, last++);
        while (last < instances && triangles + triangle_count(list, last) <= kStepTriangles)
          triangles += triangle_count(list, last++);
        draw_instances(f, worker, first, last);
      }
      draw_records(f, worker);  // what it still holds; a thread that drew nothing clears its bands
    });
    std::size_t rasterized = 0;
    double setup_ms = 0, raster_ms = 0, transform_ms = 0;
    std::vector<double> start_ms, work_ms;
    for (const Worker<T>& w : buffers.workers) {
      rasterized += w.counted;
      transform_ms += w.transform_ms / f.threads;
      setup_ms += w.setup_ms / f.threads;
      raster_ms += w.raster_ms / f.threads;
      start_ms.push_back(w.start_ms);
      work_ms.push_back(w.setup_ms + w.raster_ms);
    }
    if (!f.queued) rebalance(start_ms, work_ms);
    for (const SpanStats& s : f.stats) options.span_stats->merge(s);
    const bool is_float = std::is_same_v<T, float>;
    // setup_ms: the vertex transform's, clipping's and set-up's time (transform_ms the first), and
    // raster_ms the raster and shade stages', each the threads' mean (a thread transforms, sets up
    // and draws in turn). Clipping runs inside set-up, triangle by triangle, and shading inside the
    // raster stage, span by span and four vectors at a time: a clock read around each (38-40 ns
    // on this VM, steady_clock::now() in a loop) would cost as much as a small triangle's clip or
    // span, so neither has a clock of its own; callgrind counts them apart (README).
    frame.metadata = {{"renderer", "cpu"}, {"model", f.model->name()},
                      {"edges", f.edges == EdgeMode::ScreenLinear ? "screen-linear" : options.exact_edges ? "exact" : "model"},
                      {"precision", is_float ? "float" : "double"},
                      {"colour", options.colour8 ? "rgba8" : "float"}, {"threads", std::to_string(f.threads)},
                      {"bands", f.threads == 1 ? "one thread" : f.queued ? "queue" : "shares"},
                      {"simd", is_float ? simd_target() : "scalar"},
                      {"triangles_rasterized", std::to_string(rasterized)}, {"frame_ms", std::to_string(ms_since(start))},
                      {"setup_ms", std::to_string(setup_ms)}, {"transform_ms", std::to_string(transform_ms)},
                      {"raster_ms", std::to_string(raster_ms)}};
  }

  // The frame's settings, and the framebuffer sized; each band is cleared by its thread's first
  // draw, as it draws (raster_bands), so that its pixels are touched once, in cache, not in a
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
    const ViewportRect& vp = list.view.viewport;
    frame.resize(list.view.size.width, list.view.size.height, options.colour8 ? ColourFormat::Unorm8 : ColourFormat::Float);
    const PixelBox box{std::max(0, vp.x), std::min(frame.width, vp.x + vp.width), std::max(0, vp.y),
                       std::min(frame.height, vp.y + vp.height)};
    if (shares_.size() != std::size_t(threads)) {  // a new thread count starts from equal shares
      shares_.assign(std::size_t(threads), 1.0 / threads);
      fixed_shares_ = false;
    }
    // A frame of fewer than kQueuedBelow triangles is set up whole by every thread (2 to 640
    // triangles in the built-in scenes of large triangles: microseconds), and its bands go to
    // whichever thread is free next. On this VM a vCPU's pace changes from frame to frame, so shares fitted
    // to the last frame missed by a sixth: corridor at 1080p on two threads, one thread done at
    // 14.6 ms and the other at 18.8, then the other way round (2026-12-20).
    const bool queued = threads > 1 && !fixed_shares_ && frame_triangles(list) < kQueuedBelow;
    FrameState<T> f{list, options, buffers, frame, std::move(model), edges, varyings, inline_tw,
                    linear ? ClipAttributes::NoPerspective : ClipAttributes::Smooth, threads, queued, box,
                    std::vector<SpanStats>(stats ? std::size_t(threads) : 0)};
    if (options.record_bounds && is_float) {
      frame.error_bound_lsb.assign(frame.pixel_count(), 0.0f);
      frame.texture_bound_lsb.assign(frame.pixel_count(), 0.0f);
    }
    if (options.record_primitives) frame.primitive.assign(frame.pixel_count(), PrimitiveId{});
    // Rows above the last band (a viewport below the top of the frame) are nobody's to draw.
    const std::size_t banded = std::min(std::size_t((box.y_hi + kBandRows - 1) / kBandRows) * kBandRows, std::size_t(frame.height));
    frame.clear(frame.index(0, int(banded)), frame.pixel_count());
    owners_ = band_owners((box.y_hi + kBandRows - 1) / kBandRows, shares_);
    band_queue_.store(0, std::memory_order_relaxed);  // the pool's start orders it before the threads' claims
    buffers.workers.resize(std::size_t(threads));
    for (Worker<T>& w : buffers.workers) {
      w.records.clear();
      w.cleared = false;
      w.counted = 0;
      w.setup_ms = w.raster_ms = w.transform_ms = 0;
    }
    staging_.resize(std::size_t(threads));
    const WideDraw draw{varyings, inline_tw, (options.record_bounds && is_float) || options.record_primitives,
                        list.orthographic, f.model->lights_vertices(), f.model->shading_rate(),
                        f.model->chord_tolerance() > 0.0f};
    for (ShadeStaging& s : staging_) {  // nothing held over from a frame that stopped short; the kernel, once per draw
      s.count = s.from_triangle = 0;
      s.triangle = nullptr;
      set_wide_kernels(s, draw);
    }
    return f;
  }

  // The draw's primitives: triangles, lines or points (set-up takes a range of them).
  static std::size_t triangle_count(const DrawList& list, int i) {
    const MeshArrays& mesh = list.items[std::size_t(i)].mesh;
    return mesh.indices.size() / std::size_t(vertices_per_primitive(mesh.topology));
  }
  static std::size_t frame_triangles(const DrawList& list) {
    std::size_t n = 0;
    for (int i = 0; i < int(list.items.size()); ++i) n += triangle_count(list, i);
    return n;
  }

  // Worker `worker` transforms the vertices of instances [first, last), then sets up, in order,
  // those of their triangles that touch its rows, drawing them whenever kDrawAt wait (a queued
  // frame: all of them, drawn at its end). Each thread transforms every vertex for itself: a
  // vertex is a few nanoseconds (MetalRoughSpheresNoTextures: 3.4 ms a 1080p frame), and sharing
  // the work out made the threads wait for each other after every step, a sixth of a two-thread
  // frame there (setup_ms and raster_ms against frame_ms).
  template <class T>
  void draw_instances(FrameState<T>& f, int worker, int first, int last) {
    const auto t0 = std::chrono::steady_clock::now();
    Worker<T>& w = f.buffers.workers[std::size_t(worker)];
    w.vertices.resize(std::size_t(last - first));
    for (int i = first; i < last; ++i) {
      InstanceVertices<T>& v = w.vertices[std::size_t(i - first)];
      prepare_instance<T>(f.list, i, v);
      transform_vertices<T>(f.list, 0, v.window.size(), v);
      if constexpr (std::is_same_v<T, float>)
        if (f.model->lights_vertices()) light_vertices(f.list, v);
    }
    const double transform_ms = ms_since(t0);
    w.transform_ms += transform_ms;
    w.setup_ms += transform_ms;
    const RowShare share = row_share(f, worker);
    for (int i = first; i < last; ++i)
      for (std::size_t from = 0, n = triangle_count(f.list, i); from < n; from += kSetupPiece) {
        const auto t1 = std::chrono::steady_clock::now();
        setup_triangles<T>(f.list, w.vertices[std::size_t(i - first)], from, std::min(n, from + kSetupPiece), f.clip_mode,
                           f.varyings, share, w.records, &w.inputs);
        w.setup_ms += ms_since(t1);
        // A queued frame is drawn once, at its end: its bands are claimed once, and clipping can
        // make more records than triangles (a fan each: at most 14 a triangle, so a queued frame
        // holds at most about 28,000 records, 9 MB, a thread).
        if (!f.queued && w.records.size() >= kDrawAt) draw_records(f, worker);
      }
  }

  // Worker `worker` draws the triangles it set up, binned to its bands, band by band (draw.h);
  // draw after draw, every pixel sees the scene's triangles in scene order. Its first draw clears
  // each of its bands, whether or not a triangle touches it.
  template <class T>
  void draw_records(FrameState<T>& f, int worker) {
    Worker<T>& w = f.buffers.workers[std::size_t(worker)];
    if (w.records.empty() && w.cleared) return;
    const auto t0 = std::chrono::steady_clock::now();
    const RowShare share = row_share(f, worker);
    bin_triangles<T>(w.records, f.box, share, w.bins);
    const bool is_float = std::is_same_v<T, float>;
    const RasterJob<T> job{w.bins, f.list.items, f.list.lights, f.list.orthographic, *f.model, f.edges, f.varyings,
                           f.inline_tw, f.stats.empty() ? nullptr : &f.stats[std::size_t(worker)], f.box,
                           is_float ? &staging_[std::size_t(worker)] : nullptr, !w.cleared,
                           f.queued ? &band_queue_ : nullptr, is_float && f.model->lights_vertices(),
                           is_float ? f.model->shading_rate() : 1, is_float ? f.model->chord_tolerance() : 0.0f,
                           w.inputs.data()};
    raster_bands(job, share, f.frame);
    w.cleared = true;
    if (!f.queued || worker == 0)  // queued, every thread holds every triangle
      for (const SetupTriangleT<T>& t : w.records) w.counted += share.counts(t.row0);
    w.records.clear();
    w.inputs.clear();
    w.raster_ms += ms_since(t0);
  }

  std::vector<double> shares_;        // each thread's share of the bands (rebalance)
  bool fixed_shares_ = false;         // set by fix_band_shares: no rebalancing
  std::vector<std::uint8_t> owners_;  // this frame's band owners (band_owners of shares_)
  Buffers<float> buffers_;
  Buffers<double> buffers_double_;
  std::vector<ShadeStaging> staging_;  // one per worker
  std::atomic<int> band_queue_{0};     // the next band to claim, in a queued frame
  WorkerPool pool_;
};

CpuRenderer::CpuRenderer() : pipeline_(std::make_unique<Pipeline>()) {}
CpuRenderer::~CpuRenderer() = default;

void CpuRenderer::render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) {
  pipeline_->render(draw_list(scene, view), options, frame);
  fill_coverage_from_alpha(frame);  // the readback's part, after frame_ms (as the Mesa renderer's)
}

void CpuRenderer::fix_band_shares(const std::vector<double>& shares) { pipeline_->fix_band_shares(shares); }

void CpuRenderer::render_list(const DrawList& list, const RenderOptions& options, Image& frame) {
  pipeline_->render(list, options, frame);
}

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

}  // namespace pcphong
