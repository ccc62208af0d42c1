// A renderer that misbehaves as renderers still being written do, for the tests of isolation and
// of the runner's statuses (tests/isolation_test.sh, tests/test_runner.cpp). It is pcphong's CPU
// renderer (exact) behind the plug-in ABI, so that every render it does not spoil passes against
// Mesa. Its option misbehave= chooses how: segv_third, hang and hog spoil the third render in a
// process, wrong_size every render, flaky every second one; spoil=SCENE spoils the renders of the
// scene of that name. One library for all, so that the builds link it once.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cpu/cpu_plugin.h"
#include "pcphong/renderer_plugin.h"

namespace {

const pcphong_renderer_plugin& cpu() { return *pcphong::cpu_renderer_plugin(); }

struct Instance {
  void* cpu = nullptr;
  std::vector<unsigned char> colour;  // flaky: the spoiled copy of the frame's colour
};

int calls = 0;  // renders in this process: a fresh worker counts from 1 again
char* volatile held[1 << 16];  // hog: what it allocated, so that the allocations are not optimised away

int create(void** instance, char* error, std::size_t size) {
  auto* i = new Instance;
  *instance = i;
  return cpu().create(&i->cpu, error, size);
}

void destroy(void* instance) {
  auto* i = static_cast<Instance*>(instance);
  cpu().destroy(i->cpu);
  delete i;
}

void misbehave_on_third_call(const std::string& how) {
  if (calls != 3) return;
  if (how == "segv_third") {
    std::fprintf(stderr, "segv_third: writing through a null pointer\n");
    *static_cast<volatile int*>(nullptr) = 1;
  } else if (how == "hang") {
    std::fprintf(stderr, "hang: sleeping forever\n");
    for (;;) pause();
  } else if (how == "hog") {
    // Allocates and touches 64 MiB blocks until an allocation fails, then writes through its null
    // pointer, as a renderer that does not check malloc does.
    std::fprintf(stderr, "hog: allocating without bound\n");
    for (std::size_t k = 0;; k = (k + 1) % (1 << 16)) {
      char* block = static_cast<char*>(std::malloc(std::size_t(64) << 20));
      std::memset(block, 1, std::size_t(64) << 20);
      held[k] = block;
    }
  }
}

// Covered pixels 8 LSB off in red: a copy of the frame's colour, lent in its place.
void spoil(Instance* i, pcphong_frame* frame) {
  const std::size_t n = std::size_t(frame->width) * frame->height;
  const bool unorm8 = frame->colour_format == PCPHONG_COLOUR_UNORM8;
  const std::size_t bytes = n * (unorm8 ? 4 : 4 * sizeof(float));
  i->colour.assign(static_cast<const unsigned char*>(frame->colour), static_cast<const unsigned char*>(frame->colour) + bytes);
  for (std::size_t p = 0; p < n; ++p) {
    if (unorm8) {
      unsigned char* px = &i->colour[4 * p];
      if (px[3] > 0) px[0] = static_cast<unsigned char>(px[0] > 247 ? px[0] - 8 : px[0] + 8);
    } else {
      float* px = reinterpret_cast<float*>(i->colour.data()) + 4 * p;
      if (px[3] > 0) px[0] += px[0] > 0.9f ? -8.0f / 255 : 8.0f / 255;
    }
  }
  frame->colour = i->colour.data();
}

int render(void* instance, const pcphong_scene* scene, const pcphong_request* request, pcphong_frame* frame,
           char* error, std::size_t size) {
  auto* i = static_cast<Instance*>(instance);
  ++calls;
  // misbehave= and spoil= are this plug-in's; the other options are the CPU renderer's.
  std::string how, spoiled_scene;
  std::vector<const char*> options;
  for (const char* const* kv = request->options; kv && *kv; ++kv)
    if (std::strncmp(*kv, "spoil=", 6) == 0) spoiled_scene = *kv + 6;
    else if (std::strncmp(*kv, "misbehave=", 10) == 0) how = *kv + 10;
    else options.push_back(*kv);
  options.push_back(nullptr);
  misbehave_on_third_call(how);
  pcphong_request own = *request;
  own.options = options.data();
  const int status = cpu().render(i->cpu, scene, &own, frame, error, size);
  if (status != 0) return status;
  if (how == "wrong_size") frame->width /= 2;
  if (how == "flaky" && calls % 2 == 0) spoil(i, frame);
  if (!spoiled_scene.empty() && spoiled_scene == scene->name) spoil(i, frame);
  return 0;
}

const pcphong_renderer_plugin plugin{PCPHONG_PLUGIN_ABI_VERSION, "misbehaving",
                                     "pcphong's exact CPU renderer, spoiled on purpose (tests)", create, render, destroy};

}  // namespace

extern "C" PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin* pcphong_renderer_plugin_entry(void) { return &plugin; }
