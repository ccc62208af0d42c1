// The renderer interface. The CPU rasterizer (src/cpu/cpu_renderer.cpp) and the Mesa reference
// (reference/gl_renderer.cpp) implement it over the same Scene and View; a third renderer is one
// file and one line in src/cli/renderer_registry.cpp, or a shared library written against the C
// plug-in ABI (include/pcphong/renderer_plugin.h), loaded with --renderer PATH.so.
#pragma once
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/scene.h"
#include "core/view.h"

namespace pcphong {

// How the Mesa side shades: Phong with the normal and the eye position interpolated smooth or
// noperspective (GLSL 3.30 spec. 4.3.9), or Gouraud (the lighting in the vertex shader, the lit
// colour interpolated smooth: shaders/gouraud.vert).
enum class Interp { Smooth, NoPerspective, Gouraud };
inline const char* interp_name(Interp i) {
  return i == Interp::Smooth ? "smooth" : i == Interp::NoPerspective ? "noperspective" : "gouraud";
}
// Every interp_name, for the CLI's choices.
inline std::vector<std::string> interp_names() { return {"smooth", "noperspective", "gouraud"}; }
// "smooth" | "noperspective" | "gouraud"; false for another name.
inline bool parse_interp(const std::string& s, Interp& out) {
  for (Interp i : {Interp::Smooth, Interp::NoPerspective, Interp::Gouraud})
    if (s == interp_name(i)) return out = i, true;
  return false;
}
enum class Precision { Float, Double };

struct SpanStats;  // cpu/span_stats.h

struct RenderOptions {
  std::string model = "exact";      // CPU: the t_w model (src/cpu/models/tw_model.h)
  bool exact_edges = true;          // CPU: span ends from the exact formula
  Precision precision = Precision::Float;  // CPU: float32 like Mesa, or the double reference
  int threads = 0;                  // CPU: horizontal bands rendered in parallel; 0 = one per core
  bool record_bounds = false;       // CPU: fill Image::error_bound_lsb
  SpanStats* span_stats = nullptr;  // CPU: if set, receives the span ratios and the kernels used
  bool record_primitives = false;   // both: fill Image::primitive (Mesa: gl_PrimitiveID, a second target)
  bool colour8 = false;             // both: 8-bit colour (Image::rgba8), the fast path (Mesa: an RGBA8 target)
  Interp interp = Interp::Smooth;   // Mesa: the shading and interpolation (Interp)
  std::string backend = "egl";      // Mesa: egl | osmesa
  std::string driver = "llvmpipe";  // Mesa: llvmpipe | softpipe
  std::vector<std::string> renderer_options;  // plug-ins: "key=value" settings (--renderer-option)
};

// Thrown for a request a renderer cannot honour (unknown driver, no context). The CLI maps it to
// exit code 4.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual std::string name() const = 0;
  // Draws the scene from the view into `frame` (Image::reset: its storage is reused when it already
  // has the size, as a GL context keeps its framebuffer). The image's metadata names the renderer
  // and its settings; frame_ms is the time of the clear and the draw.
  virtual void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) = 0;
  // The same into a new image.
  Image render(const Scene& scene, const View& view, const RenderOptions& options) {
    Image frame;
    render_into(scene, view, options, frame);
    return frame;
  }
};


}  // namespace pcphong
