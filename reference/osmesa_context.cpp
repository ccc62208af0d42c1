// OSMesa context (MESA.md, "Contexts"): core profile 3.3 with a 1x1 default buffer; drawing goes to
// the renderer's FBO because OSMesa's own buffer has 24-bit depth and is y-flipped.
#include <vector>

#include <GL/osmesa.h>

#include "core/renderer.h"
#include "reference/gl_context.h"

namespace pcphong {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(context_);
      throw RenderError("OSMesa: cannot make the context current");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  void* proc(const char* name) override { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
  std::string backend() const override { return "osmesa"; }

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace pcphong
