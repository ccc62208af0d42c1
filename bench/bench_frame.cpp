// Whole frames of the CPU renderer: each built-in scene, and the Khronos scenes of many small
// triangles when ../shared/scenes is there, at 1920x1080, exact model, 8-bit colour
// (the bench subcommand's fast path), one and two threads, one framebuffer reused across frames.
// Items are shaded pixels. For profiles of the CPU side alone (perf record build/bench/pcphong_bench
// --benchmark_filter=BM_Frame/spheres); `pcphong bench` is the comparison against llvmpipe. The
// renderer's C++ face, the frame as drawn (render_list): the readback (coverage from alpha, and in
// `pcphong bench` the plug-in ABI's copy and check of the frame, outside the timed call) is not the
// renderer's time.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "cpu/cpu_renderer.h"
#include <cstdlib>

#include "io/texture_files.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_io.h"

namespace pcphong {
namespace {

void BM_Frame(benchmark::State& state, const Scene* scene_ptr, int threads) {
  const Scene& scene = *scene_ptr;
  const View view = make_view(scene, scene.cameras.empty() ? kDefaultCamera : 0, {1920, 1080});
  RenderOptions o;
  o.threads = threads;
  o.colour8 = true;
  // PCPHONG_BENCH_MODEL profiles another model's frame (perf, callgrind) the same way.
  if (const char* model = std::getenv("PCPHONG_BENCH_MODEL"); model && *model) o.model = model;
  CpuRenderer cpu;
  Image frame;
  cpu.render_into(scene, view, o, frame);  // warm-up: buffers allocated, pages faulted in
  std::size_t shaded = 0;
  for (std::uint8_t c : frame.covered) shaded += c;
  double setup_ms = 0, raster_ms = 0;
  for (auto _ : state) {
    cpu.render_list(draw_list(scene, view), o, frame);
    benchmark::DoNotOptimize(frame.rgba8.data());
    setup_ms += std::stod(frame.metadata.at("setup_ms"));
    raster_ms += std::stod(frame.metadata.at("raster_ms"));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(shaded));
  // The stages' shares of the frame (mean ms), as `pcphong bench` reports them.
  state.counters["setup_ms"] = benchmark::Counter(setup_ms / double(state.iterations()));
  state.counters["raster_ms"] = benchmark::Counter(raster_ms / double(state.iterations()));
}

// The Khronos scenes of many triangles a few pixels across, where the bar is hardest (README),
// MultiUVTest: a few large triangles, each pixel reading two textures, and LightsPunctualLamp: small
// triangles of four textures under five point lights, some blended (docs/textures.md).
const char* const kKhronosScenes[] = {"Suzanne/Suzanne.gltf", "Duck/Duck.glb",
                                      "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf",
                                      "MultiUVTest/MultiUVTest.gltf", "LightsPunctualLamp/LightsPunctualLamp.gltf"};

void register_frame(const std::string& name, const Scene* scene) {
  for (int threads : {1, 2})
    benchmark::RegisterBenchmark(("BM_Frame/" + name + "/threads:" + std::to_string(threads)).c_str(), BM_Frame, scene, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

const bool registered = [] {
  static std::vector<Scene> scenes;  // registered benchmarks keep pointers to them
  scenes.reserve(builtin_scenes().size() + std::size(kKhronosScenes));
  std::vector<std::string> names;
  for (const BuiltinScene& s : builtin_scenes()) {
    scenes.push_back(s.make());
    names.push_back(s.name);
  }
  const std::filesystem::path khronos = std::filesystem::path(PCPHONG_SHARED_SCENES) / "khronos";
  for (const char* file : kKhronosScenes) {
    const std::filesystem::path path = khronos / file;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "BM_Frame: SKIPPED %s: not found (the Khronos scenes are read from ../shared/scenes)\n",
                   path.string().c_str());
      continue;
    }
    scenes.push_back(load_gltf(path.string()));
    decode_scene_images(scenes.back(), path.string());  // drawn as they look, textures included
    names.push_back(path.parent_path().filename().string());
  }
  for (std::size_t i = 0; i < scenes.size(); ++i) register_frame(names[i], &scenes[i]);
  return true;
}();

}  // namespace
}  // namespace pcphong
