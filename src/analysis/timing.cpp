#include "analysis/timing.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "reference/mesa_renderer.h"

namespace pcphong {

FrameTimes time_frames(Renderer& r, const Scene& scene, const View& view, const RenderOptions& o, int repeat, Image& last) {
  r.render_into(scene, view, o, last);  // warm-up: LLVM compilation, caches, buffers, the model's tables
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    r.render_into(scene, view, o, last);
    ms.push_back(std::stod(last.metadata.at("frame_ms")));
  }
  return summarize(std::move(ms));
}

FrameTimes summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front(), ms.back()};
}

void time_interleaved(std::vector<TimedRenderer>& renderers, const Scene& scene, const View& view, int repeat) {
  for (TimedRenderer& r : renderers) r.ms.clear();
  // Each timed frame comes right after an untimed one of its own row (the first round's a warm-up
  // too: LLVM compilation, caches, buffers, the model's tables), so that every row is timed
  // as a renderer drawing frame after frame is, its own data in the caches. Timed right after
  // another row's frame, the first CPU row after llvmpipe's took 4-10 % longer than the same row
  // drawn again (`bench --models exact,exact,exact` at 1080p, one thread, Zen 5, 2026-12-25: Duck
  // 4.57 against 4.18 ms, Suzanne 9.96 against 9.16, corridor 8.59 against 8.21), which made
  // whichever model came first look slower than the rest.
  for (int i = 0; i < repeat; ++i)
    for (TimedRenderer& r : renderers) {
      r.renderer->render_into(scene, view, r.options, r.last);
      r.renderer->render_into(scene, view, r.options, r.last);
      r.ms.push_back(std::stod(r.last.metadata.at("frame_ms")));
    }
}

double median_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> r;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) r.push_back(a[i] / b[i]);
  return r.empty() ? 0.0 : summarize(r).median;
}

RenderOptions llvmpipe_fastest_options() {
  RenderOptions o;
  o.colour8 = true;
  return o;
}

std::unique_ptr<Renderer> make_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat,
                                                int& lp_num_threads) {
  lp_num_threads = threads;
  if (threads == 1) {  // the choice between 0 and 1 is made on a few frames; the timing is the caller's
    Image frame;
    time_llvmpipe_fastest(scene, view, threads, std::min(repeat, 3), frame, lp_num_threads);
  }
  setenv("LP_NUM_THREADS", std::to_string(lp_num_threads).c_str(), 1);
  return make_mesa_renderer();
}

FrameTimes time_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat, Image& last,
                                 int& lp_num_threads) {
  const RenderOptions o = llvmpipe_fastest_options();
  FrameTimes best;
  lp_num_threads = -1;
  for (int lp : threads == 1 ? std::vector<int>{0, 1} : std::vector<int>{threads}) {
    setenv("LP_NUM_THREADS", std::to_string(lp).c_str(), 1);
    const auto mesa = make_mesa_renderer();
    Image frame;
    const FrameTimes t = time_frames(*mesa, scene, view, o, repeat, frame);
    if (lp_num_threads < 0 || t.median < best.median) {
      best = t;
      lp_num_threads = lp;
      last = std::move(frame);
    }
  }
  return best;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

}  // namespace pcphong
