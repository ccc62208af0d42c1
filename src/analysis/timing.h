// Frame timing shared by bench, trade and scaling: a warm-up frame, then timed ones into one image
// (as a GL context draws into one framebuffer), each frame's own frame_ms (the renderers time the
// clear and the draw only: core/renderer.h).
#pragma once
#include "core/renderer.h"

namespace pcphong {

struct FrameTimes {
  double median = 0, min = 0, max = 0;  // ms
};

// One warm-up frame, then `repeat` timed ones; `last` holds the last frame.
FrameTimes time_frames(Renderer& r, const Scene& scene, const View& view, const RenderOptions& o, int repeat, Image& last);

// llvmpipe in its fastest configuration for `threads`: an RGBA8 target (RenderOptions::colour8),
// LP_NUM_THREADS = threads, and for one thread the faster of 0 (rasterise in the calling thread)
// and 1 (one worker). The variable is read when a context is made, so each setting gets a
// renderer of its own. Sets `lp_num_threads` to the setting that won.
FrameTimes time_llvmpipe_fastest(const Scene& scene, const View& view, int threads, int repeat, Image& last,
                                 int& lp_num_threads);

// The process's peak resident memory so far, MB.
double peak_rss_mb();

}  // namespace pcphong
