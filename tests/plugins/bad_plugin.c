/* Plug-ins that break the ABI's rules, one per BAD_* definition (tests/CMakeLists.txt), for the
 * tests that pcphong rejects each with one line, exit code 4 and no output file. Where nothing is
 * wrong, it draws a grey square. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pcphong/renderer_plugin.h>

typedef struct {
  float *rgba, *depth;
  uint8_t *covered;
} Frame;

static int create(void **instance, char *error, size_t size) {
#ifdef BAD_CREATE
  snprintf(error, size, "no licence for this renderer\nsecond line that must not show");
  return 1;
#endif
  (void)error, (void)size;
  *instance = calloc(1, sizeof(Frame));
  return 0;
}

static void destroy(void *instance) {
  Frame *f = instance;
  free(f->rgba), free(f->depth), free(f->covered), free(f);
}

static int render(void *instance, const pcphong_scene *s, const pcphong_request *request, pcphong_frame *out,
                  char *error, size_t size) {
  (void)request;
  Frame *f = instance;
  uint32_t w = s->view.width, h = s->view.height;
#ifdef BAD_RENDER
  snprintf(error, size, "the GPU model ran out of registers");
  return 1;
#endif
#ifdef BAD_SIZE
  w /= 2;
#endif
  const size_t n = (size_t)w * h;
  f->rgba = realloc(f->rgba, 4 * n * sizeof(float)), f->depth = realloc(f->depth, n * sizeof(float));
  f->covered = realloc(f->covered, n);
  if (!f->rgba || !f->depth || !f->covered) return snprintf(error, size, "out of memory"), 1;
  for (size_t i = 0; i < n; ++i) {
    const int inside = (i % w) > w / 4 && (i % w) < 3 * w / 4 && (i / w) > h / 4 && (i / w) < 3 * h / 4;
    f->covered[i] = (uint8_t)inside, f->depth[i] = inside ? 0.5f : 1.0f;
    for (int c = 0; c < 4; ++c) f->rgba[4 * i + (size_t)c] = inside ? 0.5f : 0.0f;
  }
#ifdef BAD_NAN
  f->rgba[4 * (n / 2 + w / 2) + 1] = NAN;
#endif
#ifdef BAD_DEPTH
  f->depth[n / 2] = 2.0f;
#endif
#ifdef BAD_COVERAGE
  f->covered[n / 2 + 3] = 2;
#endif
  *out = (pcphong_frame){w, h, PCPHONG_COLOUR_FLOAT, f->rgba, f->depth, f->covered, NULL, NULL, NULL};
#ifdef BAD_ALPHA_COVERAGE /* breaks no rule: no coverage array, the alpha says it */
  out->covered = NULL;
#endif
  return 0;
}

static const pcphong_renderer_plugin plugin = {
#ifdef BAD_ABI
    PCPHONG_PLUGIN_ABI_VERSION + 1,
#elif defined(BAD_VERSION1) /* breaks no rule: an ABI version-1 plug-in, which still loads */
    1u,
#else
    PCPHONG_PLUGIN_ABI_VERSION,
#endif
#ifdef BAD_NAME
    "cpu",
#else
    "grey-square",
#endif
    "a grey square, or a broken rule (tests)", create, render, destroy};

#ifndef BAD_NO_ENTRY
PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin *pcphong_renderer_plugin_entry(void) { return &plugin; }
#else
PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin *some_other_entry(void) { return &plugin; }
#endif
