// pcphong's `affine` model (paper: the classic screen-linear interpolation) as a plug-in: the
// built-in CPU renderer's own descriptor (src/cpu/cpu_plugin.cpp), held to model=affine. Its images
// equal the built-in `--model affine` bit for bit (tests/plugin_test.sh); it shows a C++ renderer
// behind the C ABI, and that a plug-in sees exactly what the built-in renderer sees.
#include <cstdio>
#include <cstring>
#include <vector>

#include "cpu/cpu_plugin.h"
#include "pcphong/renderer_plugin.h"

namespace {

const pcphong_renderer_plugin& cpu() { return *pcphong::cpu_renderer_plugin(); }

int create(void** instance, char* error, std::size_t size) { return cpu().create(instance, error, size); }

void destroy(void* instance) { cpu().destroy(instance); }

int render(void* instance, const pcphong_scene* scene, const pcphong_request* request, pcphong_frame* frame,
           char* error, std::size_t size) {
  std::vector<const char*> options = {"model=affine"};
  for (const char* const* kv = request->options; kv && *kv; ++kv) {
    if (std::strncmp(*kv, "model=", 6) == 0) {
      std::snprintf(error, size, "affine is the affine model: it takes no %s", *kv);
      return 1;
    }
    options.push_back(*kv);
  }
  options.push_back(nullptr);
  pcphong_request affine = *request;
  affine.options = options.data();
  return cpu().render(instance, scene, &affine, frame, error, size);
}

const pcphong_renderer_plugin plugin{PCPHONG_PLUGIN_ABI_VERSION, "affine",
                                     "pcphong's affine model (screen-linear t_w) as a plug-in", create, render, destroy};

}  // namespace

extern "C" PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin* pcphong_renderer_plugin_entry(void) { return &plugin; }
