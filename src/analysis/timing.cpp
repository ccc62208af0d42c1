#include "analysis/timing.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace pcphong {

FrameTimes time_frames(Renderer& r, const Scene& scene, const View& view, const RenderOptions& o, int repeat, Image& last) {
  r.render_into(scene, view, o, last);  // warm-up: LLVM compilation, caches, buffers, the model's tables
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    r.render_into(scene, view, o, last);
    ms.push_back(std::stod(last.metadata.at("frame_ms")));
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front(), ms.back()};
}

FrameTimes time_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat, Image& last,
                                 int& lp_num_threads) {
  RenderOptions o;
  o.colour8 = true;
  FrameTimes best;
  lp_num_threads = -1;
  for (int lp : threads == 1 ? std::vector<int>{0, 1} : std::vector<int>{threads}) {
    setenv("LP_NUM_THREADS", std::to_string(lp).c_str(), 1);
    const auto mesa = make_renderer("mesa");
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
