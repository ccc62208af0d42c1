// An offscreen OpenGL 3.3+ core context, current on the calling thread while the object lives.
// egl_context.cpp (EGL surfaceless) and osmesa_context.cpp (OSMesa) are the only files that
// include their libraries; everything else sees this interface.
#pragma once
#include <memory>
#include <string>

namespace pcphong {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // A GL entry point, or nullptr.
  virtual void* proc(const char* name) = 0;
  virtual std::string backend() const = 0;
};

// Both throw RenderError with one line when no context can be had. The Gallium driver must be
// chosen (GALLIUM_DRIVER) before the call.
std::unique_ptr<GlContext> make_egl_context();
std::unique_ptr<GlContext> make_osmesa_context();

}  // namespace pcphong
