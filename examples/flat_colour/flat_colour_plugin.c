/* The smallest pcphong renderer plug-in that works: each triangle in one flat colour (its material's
 * ambient plus diffuse), depth-tested, no lighting, no clipping (a triangle with a vertex behind the
 * eye is skipped). `pcphong compare --renderer ./flat_colour.so SCENE` runs it against Mesa and
 * fails it, as it should: it is not Phong shading. Build: see CMakeLists.txt beside it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pcphong/renderer_plugin.h>

typedef struct {
  uint32_t width, height;
  float *rgba, *depth;
  uint8_t *covered;
} Frame;

static int create(void **instance, char *error, size_t size) {
  *instance = calloc(1, sizeof(Frame));
  if (!*instance) snprintf(error, size, "out of memory");
  return *instance ? 0 : 1;
}

static void destroy(void *instance) {
  Frame *f = instance;
  free(f->rgba), free(f->depth), free(f->covered), free(f);
}

/* Object space to window coordinates (x, y in pixels, z in [0, 1]); 0 if behind the eye. */
static int to_window(const pcphong_instance *in, const pcphong_view *v, const float *p, float out[3]) {
  float c[4];
  for (int r = 0; r < 4; ++r) c[r] = in->mvp[r] * p[0] + in->mvp[4 + r] * p[1] + in->mvp[8 + r] * p[2] + in->mvp[12 + r];
  if (c[3] <= 0) return 0;
  out[0] = v->viewport[0] + (c[0] / c[3] + 1) * 0.5f * v->viewport[2];
  out[1] = v->viewport[1] + (c[1] / c[3] + 1) * 0.5f * v->viewport[3];
  out[2] = (c[2] / c[3] + 1) * 0.5f;
  return 1;
}

static float edge(const float *a, const float *b, float x, float y) {
  return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
}

static void draw_triangle(Frame *f, float w[3][3], const float colour[3], int double_sided, int mirrored) {
  const float area = edge(w[0], w[1], w[2][0], w[2][1]);
  /* Counter-clockwise is front, clockwise when the instance is mirrored. */
  if (area == 0 || ((mirrored ? -area : area) < 0 && !double_sided)) return;
  int x0 = (int)fmaxf(0, floorf(fminf(w[0][0], fminf(w[1][0], w[2][0]))));
  int x1 = (int)fminf((float)f->width - 1, ceilf(fmaxf(w[0][0], fmaxf(w[1][0], w[2][0]))));
  int y0 = (int)fmaxf(0, floorf(fminf(w[0][1], fminf(w[1][1], w[2][1]))));
  int y1 = (int)fminf((float)f->height - 1, ceilf(fmaxf(w[0][1], fmaxf(w[1][1], w[2][1]))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      const float b0 = edge(w[1], w[2], px, py) / area, b1 = edge(w[2], w[0], px, py) / area, b2 = 1 - b0 - b1;
      if (b0 < 0 || b1 < 0 || b2 < 0) continue;
      const float z = b0 * w[0][2] + b1 * w[1][2] + b2 * w[2][2];
      const size_t i = (size_t)y * f->width + (size_t)x;
      if (z < 0 || z >= f->depth[i]) continue;
      f->depth[i] = z, f->covered[i] = 1;
      memcpy(&f->rgba[4 * i], colour, 3 * sizeof(float)), f->rgba[4 * i + 3] = 1;
    }
}

static int render(void *instance, const pcphong_scene *s, const pcphong_request *request, pcphong_frame *out,
                  char *error, size_t size) {
  (void)request;
  Frame *f = instance;
  const size_t n = (size_t)s->view.width * s->view.height;
  f->width = s->view.width, f->height = s->view.height;
  f->rgba = realloc(f->rgba, 4 * n * sizeof(float)), f->depth = realloc(f->depth, n * sizeof(float));
  f->covered = realloc(f->covered, n);
  if (!f->rgba || !f->depth || !f->covered) return snprintf(error, size, "out of memory"), 1;
  memset(f->rgba, 0, 4 * n * sizeof(float)), memset(f->covered, 0, n);
  for (size_t i = 0; i < n; ++i) f->depth[i] = 1;
  for (uint32_t k = 0; k < s->instance_count; ++k) {
    const pcphong_instance *in = &s->instances[k];
    const pcphong_mesh *m = &s->meshes[in->mesh];
    const pcphong_material *mat = &s->materials[in->material];
    const float colour[3] = {mat->ambient[0] + mat->diffuse[0], mat->ambient[1] + mat->diffuse[1],
                             mat->ambient[2] + mat->diffuse[2]};
    for (uint32_t t = 0; t + 2 < m->index_count; t += 3) {
      float w[3][3];
      int visible = 1;
      for (int j = 0; j < 3; ++j) visible &= to_window(in, &s->view, &m->positions[3 * m->indices[t + j]], w[j]);
      if (visible) draw_triangle(f, w, colour, mat->double_sided, in->mirrored);
    }
  }
  *out = (pcphong_frame){f->width, f->height, PCPHONG_COLOUR_FLOAT, f->rgba, f->depth, f->covered, NULL, NULL, NULL};
  return 0;
}

static const pcphong_renderer_plugin plugin = {PCPHONG_PLUGIN_ABI_VERSION, "flat-colour",
                                               "one flat colour per triangle (the minimal example)", create, render,
                                               destroy};

PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin *pcphong_renderer_plugin_entry(void) { return &plugin; }
