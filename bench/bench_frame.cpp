// Whole frames of the CPU renderer: each built-in scene at 1920x1080, exact model, 8-bit colour
// (the bench subcommand's fast path), one and two threads, one framebuffer reused across frames.
// Items are shaded pixels. For profiles of the CPU side alone (perf record build/bench/pcphong_bench
// --benchmark_filter=BM_Frame/spheres); `pcphong bench` is the comparison against llvmpipe. The
// renderer's C++ face: the plug-in ABI's readback (a copy and a check of the frame, outside the
// timed call in `pcphong bench`) is not the renderer's time.
#include <benchmark/benchmark.h>

#include "core/renderer.h"
#include "scene/builtin_scenes.h"

namespace pcphong {
namespace {

void BM_Frame(benchmark::State& state, const BuiltinScene* builtin, int threads) {
  const Scene scene = builtin->make();
  const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, {1920, 1080});
  RenderOptions o;
  o.threads = threads;
  o.colour8 = true;
  const auto cpu = make_cpu_renderer();
  Image frame;
  cpu->render_into(scene, view, o, frame);  // warm-up: buffers allocated, pages faulted in
  std::size_t shaded = 0;
  for (std::uint8_t c : frame.covered) shaded += c;
  for (auto _ : state) {
    cpu->render_into(scene, view, o, frame);
    benchmark::DoNotOptimize(frame.rgba8.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(shaded));
}

const bool registered = [] {
  for (const BuiltinScene& s : builtin_scenes())
    for (int threads : {1, 2})
      benchmark::RegisterBenchmark(("BM_Frame/" + s.name + "/threads:" + std::to_string(threads)).c_str(), BM_Frame, &s, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace pcphong
