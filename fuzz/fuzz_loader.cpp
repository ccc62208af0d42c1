// libFuzzer target: the glTF/GLB loader and scene building, its images' decoding (PNG, JPEG), then
// a tiny CPU render of whatever loads. Any crash, sanitizer report, hang, or exception other than SceneError is a finding.
// Build and run: docs/testing.md.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <new>
#include <string>

#include "core/renderer.h"
#include "cpu/cpu_renderer.h"
#include "io/texture_files.h"
#include "scene/gltf_io.h"

namespace {

std::string scratch_path(bool glb) {
  static const std::string base = "/tmp/pcphong_fuzz_" + std::to_string(getpid());
  return base + (glb ? ".glb" : ".gltf");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  const std::string path = scratch_path(glb);
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    pcphong::Scene scene = pcphong::load_gltf(path);
    pcphong::decode_scene_images(scene, path);
    std::size_t triangles = 0;
    for (const pcphong::Instance& i : scene.instances) triangles += scene.meshes[std::size_t(i.mesh)].indices.size() / 3;
    if (triangles > 0 && triangles < 20000) {
      const pcphong::View view = pcphong::make_view(scene, scene.cameras.empty() ? pcphong::kDefaultCamera : 0, {24, 16});
      pcphong::RenderOptions options;
      options.threads = 1;
      pcphong::make_cpu_renderer()->render(scene, view, options);
    }
  } catch (const pcphong::SceneError&) {
  } catch (const std::bad_alloc&) {
  }
  return 0;
}
