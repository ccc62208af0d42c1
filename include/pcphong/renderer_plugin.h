/* pcphong renderer plug-in ABI, version 2 (version 1 plug-ins still load).
 *
 * A renderer plug-in is a shared library that pcphong loads with dlopen (`--renderer PATH.so`) and
 * holds against Mesa pixel by pixel, exactly as it holds its own CPU renderer (which is registered
 * through this same interface: src/cpu/cpu_plugin.cpp). It exports one function,
 *
 *     const pcphong_renderer_plugin* pcphong_renderer_plugin_entry(void);
 *
 * returning a descriptor that lives as long as the library. pcphong reads `abi_version` first and
 * refuses a descriptor whose version is neither 1 nor PCPHONG_PLUGIN_ABI_VERSION.
 *
 * Version 2 adds, at the end of pcphong_scene, the material inputs of textured and vertex-coloured
 * draws: per mesh its texture coordinates, colours, tangents and topology (triangles, lines or
 * points; lit or not), per material its factors and five textures (base colour, metallic-roughness,
 * occlusion, emissive, normal), and the textures with every mip level and their sampler state; and,
 * at the end of pcphong_frame, the texture part of the error bound. Version 1's structs are
 * unchanged; a version-1 plug-in is given the same scene and never reads the new fields, and a
 * scene that has material inputs, points or lines is refused for it with one line (it would draw
 * them grey, or as triangles).
 *
 * The scene arrives loaded and resolved for one view, as the reference's shaders receive it:
 * meshes in object space, per instance the float matrices of the vertex shader, materials as Phong
 * coefficients, lights in eye space, and the GL view (projection, viewport, framebuffer size). The
 * plug-in draws it into a frame it owns (RGBA colour in float or 8-bit, window depth, optionally
 * coverage), which pcphong reads and checks before the next call (as glReadPixels reads a
 * framebuffer).
 *
 * Conventions: matrices are column-major (glUniformMatrix4fv order); rows of every per-pixel array
 * run bottom to top (GL window coordinates: pixel (x, y) is element y * width + x); depth is window
 * depth in [0, 1], 1 where nothing was drawn. Lighting is pcphong's Phong (src/core/lighting.h,
 * shaders/phong.frag). Only C types cross this boundary; every pointer pcphong passes is valid for
 * the duration of the call only.
 */
#ifndef PCPHONG_RENDERER_PLUGIN_H
#define PCPHONG_RENDERER_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PCPHONG_PLUGIN_ABI_VERSION 2u

#if defined(_WIN32)
#define PCPHONG_PLUGIN_EXPORT __declspec(dllexport)
#else
#define PCPHONG_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* One primitive list with one material: triangles, unless its pcphong_mesh_inputs (version 2) say
 * lines or points. */
typedef struct pcphong_mesh {
  const float* positions;   /* 3 floats per vertex, object space */
  const float* normals;     /* 3 floats per vertex, unit length (zeros where unlit) */
  uint32_t vertex_count;
  const uint32_t* indices;  /* 3 per triangle (2 per line, 1 per point), each < vertex_count;
                               counter-clockwise is front */
  uint32_t index_count;
} pcphong_mesh;

/* A mesh placed in the world, with the matrices the reference's vertex shader receives (rounded to
 * float from double products, so that a plug-in that starts from them starts from Mesa's bits). */
typedef struct pcphong_instance {
  uint32_t mesh;              /* index into pcphong_scene.meshes */
  uint32_t material;          /* index into pcphong_scene.materials */
  float model_view[16];       /* object to eye */
  float mvp[16];              /* object to clip */
  float normal_matrix[9];     /* inverse transpose of model_view's upper 3x3 (column-major 3x3) */
  int32_t mirrored;           /* 1: negative determinant, the winding flips (glTF 2.0 spec. 3.5.3) */
  double world[16];           /* object to world, for plug-ins that compute their own products */
} pcphong_instance;

/* Phong coefficients (src/core/lighting.h: mapped from glTF metallic-roughness). */
typedef struct pcphong_material {
  float ambient[3];
  float diffuse[3];
  float specular[3];
  float shininess;
  int32_t double_sided;       /* 0: back faces are culled */
} pcphong_material;

enum {
  PCPHONG_LIGHT_DIRECTIONAL = 0,
  PCPHONG_LIGHT_POINT = 1,
  PCPHONG_LIGHT_SPOT = 2
};

/* A light in eye space, its intensity folded into its colour (the shader's uniforms). */
typedef struct pcphong_light {
  int32_t type;               /* PCPHONG_LIGHT_* */
  float position[3];          /* point, spot */
  float to_light[3];          /* directional: unit, towards the light */
  float spot_direction[3];    /* spot: unit, the direction it shines */
  float color[3];
  float range;                /* 0 = infinite */
  float cos_outer, cos_inner; /* spot cone */
} pcphong_light;

typedef struct pcphong_view {
  uint32_t width, height;     /* the framebuffer */
  int32_t viewport[4];        /* glViewport(x, y, w, h) inside it */
  double view[16];            /* world to eye */
  double projection[16];      /* eye to clip, GL conventions (depth range [-1, 1]) */
  int32_t orthographic;       /* 1: the eye vector is +Z, not -position */
} pcphong_view;

enum { PCPHONG_TOPOLOGY_TRIANGLES = 0, PCPHONG_TOPOLOGY_LINES = 1, PCPHONG_TOPOLOGY_POINTS = 2 };

/* Version 2. A mesh's material inputs and topology, parallel to pcphong_scene.meshes: NULL where
 * absent. Lines and points are drawn as llvmpipe draws GL_LINES and GL_POINTS of width and size 1
 * (docs/points-and-lines.md); an unlit mesh (points or lines without normals) takes the base colour
 * as its colour, and is drawn with its material inputs. */
typedef struct pcphong_mesh_inputs {
  const float* texcoords[2];  /* TEXCOORD_0, TEXCOORD_1: 2 floats per vertex (glTF uv: origin top left) */
  const float* colors;        /* COLOR_0: 4 floats per vertex, linear RGBA in [0, 1]; NULL = white */
  const float* tangents;      /* TANGENT: 4 floats per vertex, object space, w the bitangent's sign;
                                 NULL = none (the material's normal texture is then not read) */
  uint32_t topology;          /* PCPHONG_TOPOLOGY_* */
  int32_t unlit;              /* 1: colour = base colour, no lighting */
} pcphong_mesh_inputs;

enum { PCPHONG_WRAP_REPEAT = 0, PCPHONG_WRAP_CLAMP_TO_EDGE = 1, PCPHONG_WRAP_MIRRORED_REPEAT = 2 };
enum { PCPHONG_FILTER_NEAREST = 0, PCPHONG_FILTER_LINEAR = 1 };
enum { PCPHONG_MIP_NONE = 0, PCPHONG_MIP_NEAREST = 1, PCPHONG_MIP_LINEAR = 2 };

typedef struct pcphong_mip_level {
  uint32_t width, height;
  const uint8_t* rgba;        /* width * height * 4 bytes, rows as the image stores them (top first: t = 0) */
} pcphong_mip_level;

/* Version 2. A texture: every level of the mip chain pcphong built (and uploads to GL), and its
 * sampler state. Base colour and emissive textures are sampled as sRGB (GL_SRGB8_ALPHA8),
 * metallic-roughness and occlusion ones as linear (GL_RGBA8): the slot decides, not the texture. */
typedef struct pcphong_texture {
  const pcphong_mip_level* levels;  /* level 0 first, down to 1x1 */
  uint32_t level_count;
  uint32_t wrap_s, wrap_t;          /* PCPHONG_WRAP_* */
  uint32_t mag_filter, min_filter;  /* PCPHONG_FILTER_* */
  uint32_t mip_filter;              /* PCPHONG_MIP_* */
} pcphong_texture;

/* Version 2. A texture a material reads, at the mesh's texcoords[texcoord]. */
typedef struct pcphong_texture_ref {
  int32_t texture;                  /* index into pcphong_scene.textures, or -1: not read (texel 1) */
  uint32_t texcoord;                /* 0 or 1 */
} pcphong_texture_ref;

/* Version 2. A material's inputs, parallel to pcphong_scene.materials. A draw whose material reads
 * a texture, has an alpha cutoff or blends, or whose mesh has colours, takes its coefficients per pixel
 * (src/core/lighting.h, phong_at), each texel 1 where its texture is not read:
 *   base = base_color_factor * base colour texel * COLOR_0 (colour 1 without colours)
 *   with a metallic-roughness texture: m = metallic * texel.b, s = clamp(2 / a^2 - 2, 1, 128) with
 *     a = (roughness * texel.g)^2, 1 - m and 0.04 (1 - m) rounded per pixel; without one, metallic,
 *     one_minus_metallic, dielectric_specular and pcphong_material's shininess as given
 *   ambient 0.05 base, times (1 - occlusion_strength) + occlusion texel.r * occlusion_strength with
 *     an occlusion texture, plus emissive * emissive texel; diffuse base (1 - m); specular
 *     0.04 (1 - m) + base m.
 * pcphong_material's ambient, diffuse and specular are then unused (its double_sided holds). */
typedef struct pcphong_material_inputs {
  float base_color_factor[4];
  float metallic, one_minus_metallic;
  float dielectric_specular[3];
  float roughness;
  float occlusion_strength;
  float emissive[3];                /* emissiveFactor * KHR_materials_emissive_strength */
  pcphong_texture_ref base_color, metallic_roughness, occlusion, emissive_texture;
  float alpha_cutoff;               /* alphaMode MASK: a pixel whose base alpha is below it is
                                       discarded (no colour, no depth); -1: none is */
  int32_t blend;                    /* alphaMode BLEND: 1 blends the lit colour over the frame in
                                       draw order with the base alpha a, as GL's SRC_ALPHA,
                                       ONE_MINUS_SRC_ALPHA (rgb: c a + d (1 - a); alpha:
                                       a + d_a (1 - a); each step rounded); depth is written as
                                       for any fragment */
  /* A tangent-space normal texture (linear), read where the mesh has tangents: with t =
   * normalize(T), T the tangent times model_view's upper 3x3 and interpolated, b = cross(n, t) w,
   * m = normalize((2 texel.rgb - 1) * (normal_scale, normal_scale, 1)), the normal lit is
   * normalize((t m.x + b m.y) + n m.z), before a back face's flip (src/core/lighting.h, normal_mapped). */
  pcphong_texture_ref normal_texture;
  float normal_scale;
} pcphong_material_inputs;

typedef struct pcphong_scene {
  const pcphong_mesh* meshes;
  uint32_t mesh_count;
  const pcphong_instance* instances;  /* drawn in this order */
  uint32_t instance_count;
  const pcphong_material* materials;
  uint32_t material_count;
  const pcphong_light* lights;        /* at most 8 */
  uint32_t light_count;
  pcphong_view view;
  const char* name;                   /* for messages */
  /* Version 2. */
  const pcphong_mesh_inputs* mesh_inputs;          /* mesh_count entries */
  const pcphong_material_inputs* material_inputs;  /* material_count entries */
  const pcphong_texture* textures;
  uint32_t texture_count;
} pcphong_scene;

enum {
  PCPHONG_COLOUR_FLOAT = 0,   /* 4 floats per pixel, unclamped (a GL_RGBA32F target) */
  PCPHONG_COLOUR_UNORM8 = 1   /* 4 bytes per pixel, as GL converts to an RGBA8 target */
};

/* What pcphong asks of one render. */
typedef struct pcphong_request {
  uint32_t colour_format;     /* PCPHONG_COLOUR_*: the format pcphong would like; either is accepted */
  uint32_t threads;           /* threads the plug-in may use; 0 = its own choice */
  int32_t want_primitives;    /* 1: fill pcphong_frame.primitive if the plug-in can */
  int32_t want_error_bounds;  /* 1: fill pcphong_frame.error_bound_lsb if the plug-in can */
  /* Renderer settings as "key=value" strings, NULL-terminated (`--renderer-option`; for pcphong's
   * own renderer model=, edges=, precision=). A plug-in fails on a key it does not know. */
  const char* const* options;
} pcphong_request;

/* The frame a plug-in drew, in memory it owns until its next render or destroy call. */
typedef struct pcphong_frame {
  uint32_t width, height;     /* must equal the view's framebuffer size */
  uint32_t colour_format;     /* PCPHONG_COLOUR_* */
  const void* colour;         /* width * height pixels */
  const float* depth;         /* width * height */
  const uint8_t* covered;     /* optional (NULL): width * height, 1 where a fragment was written,
                                 else 0. NULL: the colour's alpha is the coverage (a pixel is covered
                                 where alpha > 0), as pcphong reads Mesa's framebuffer and as its own
                                 renderer lends its frame: cleared to alpha 0, alpha 1 written */
  const uint32_t* primitive;  /* optional (NULL): 2 per pixel, triangle index in its mesh and
                                 instance index, 0xffffffff where nothing was drawn */
  const float* error_bound_lsb;  /* optional (NULL): a bound on each pixel's colour error, in LSB */
  const char* const* metadata;   /* optional (NULL): "key", "value", ..., NULL; shown in reports */
  /* Version 2, optional (NULL), with error_bound_lsb only: the part of each pixel's bound that its
   * material inputs' reads add (another texel or weight, the colours' spread), 0 where none;
   * compare classifies a difference that needs it as "another texel or weight". */
  const float* texture_bound_lsb;
} pcphong_frame;

/* Every call returns 0 on success; on failure, non-zero with a one-line message written to `error`
 * (at most error_size bytes, NUL-terminated). */
typedef struct pcphong_renderer_plugin {
  uint32_t abi_version;       /* PCPHONG_PLUGIN_ABI_VERSION (or 1); read before anything else */
  const char* name;           /* short, no spaces: names the renderer in reports */
  const char* description;    /* one line */
  int (*create)(void** instance, char* error, size_t error_size);
  int (*render)(void* instance, const pcphong_scene* scene, const pcphong_request* request, pcphong_frame* frame,
                char* error, size_t error_size);
  void (*destroy)(void* instance);
} pcphong_renderer_plugin;

/* The one symbol a plug-in exports. */
#define PCPHONG_PLUGIN_ENTRY_SYMBOL "pcphong_renderer_plugin_entry"
typedef const pcphong_renderer_plugin* (*pcphong_renderer_plugin_entry_fn)(void);
PCPHONG_PLUGIN_EXPORT const pcphong_renderer_plugin* pcphong_renderer_plugin_entry(void);

#ifdef __cplusplus
}
#endif

#endif /* PCPHONG_RENDERER_PLUGIN_H */
