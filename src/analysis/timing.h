// Frame timing shared by bench, trade and scaling: a warm-up frame, then timed ones into one image
// (as a GL context draws into one framebuffer), each frame's own frame_ms (the renderers time the
// clear and the draw only: core/renderer.h).
#pragma once
#include <vector>

#include "core/renderer.h"

namespace pcphong {

struct FrameTimes {
  double median = 0, min = 0, max = 0;  // ms
};

// One warm-up frame, then `repeat` timed ones; `last` holds the last frame.
FrameTimes time_frames(Renderer& r, const Scene& scene, const View& view, const RenderOptions& o, int repeat, Image& last);

// The median, min and max of frame times.
FrameTimes summarize(std::vector<double> ms);

// Renderers timed side by side, for a ratio that a change of the machine's pace cannot bend:
// `repeat` rounds in which each renderer in turn draws two frames, the second timed (the first
// the warm-up, and its own data in the caches rather than the last renderer's: timing.cpp). This VM's
// pace moves by up to 1.5x over tens of seconds (the same binary, minutes apart: 'spheres' 11.9 ms
// and 16.5 ms), so renderers timed one after the other could be compared across a change of pace.
struct TimedRenderer {
  Renderer* renderer;
  RenderOptions options;
  std::vector<double> ms;  // frame_ms of each round
  Image last;              // the last frame
};
void time_interleaved(std::vector<TimedRenderer>& renderers, const Scene& scene, const View& view, int repeat);

// The median over rounds of a[i] / b[i]: how much slower a is than b, frame against the frame
// drawn next to it.
double median_ratio(const std::vector<double>& a, const std::vector<double>& b);

// llvmpipe in its fastest configuration for `threads`: an RGBA8 target (RenderOptions::colour8),
// LP_NUM_THREADS = threads, and for one thread the faster of 0 (rasterise in the calling thread)
// and 1 (one worker). The variable is read when a context is made, so each setting gets a
// renderer of its own. Sets `lp_num_threads` to the setting that won.
// make_llvmpipe_fastest makes that renderer (the choice timed over `repeat` frames each), and
// leaves LP_NUM_THREADS at its setting.
FrameTimes time_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat, Image& last,
                                 int& lp_num_threads);
std::unique_ptr<Renderer> make_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat,
                                                int& lp_num_threads);
RenderOptions llvmpipe_fastest_options();  // its RenderOptions: the RGBA8 target

// The process's peak resident memory so far, MB.
double peak_rss_mb();

}  // namespace pcphong
