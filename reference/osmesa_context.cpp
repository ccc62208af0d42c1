// OSMesa context (MESA.md, "Contexts"): core profile 3.3 with a 1x1 default buffer; drawing goes to
// the renderer's FBO because OSMesa's own buffer has 24-bit depth and is y-flipped. libOSMesa is
// loaded here, when a context is asked for, not when the program starts: it brings libLLVM with
// it (48 MB resident, measured), which a CPU-only run does not need. OSMesa is optional at build
// time (Mesa 25.1 removed it): without its header, asking for it is one clear error.
#include "core/renderer.h"
#include "reference/gl_context.h"

#if !PCPHONG_HAVE_OSMESA

namespace pcphong {

std::unique_ptr<GlContext> make_osmesa_context() {
  throw RenderError("OSMesa: this pcphong was built without OSMesa (no osmesa.h); use --backend egl");
}

}  // namespace pcphong

#else

#include <dlfcn.h>

#include <vector>

#include <GL/osmesa.h>

namespace pcphong {
namespace {

// The four entry points used, from the library Debian's libosmesa6 installs.
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

// Loaded once and kept for the life of the process (Mesa's JIT code may outlive a context).
const OsMesaLibrary& osmesa() {
  static const OsMesaLibrary lib = [] {
    constexpr const char* kName = "libOSMesa.so.8";
    void* handle = dlopen(kName, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw RenderError(std::string("OSMesa: cannot load ") + kName + " (" + dlerror() + ")");
    OsMesaLibrary l;
    l.create = reinterpret_cast<decltype(l.create)>(dlsym(handle, "OSMesaCreateContextAttribs"));
    l.make_current = reinterpret_cast<decltype(l.make_current)>(dlsym(handle, "OSMesaMakeCurrent"));
    l.destroy = reinterpret_cast<decltype(l.destroy)>(dlsym(handle, "OSMesaDestroyContext"));
    l.get_proc = reinterpret_cast<decltype(l.get_proc)>(dlsym(handle, "OSMesaGetProcAddress"));
    if (!l.create || !l.make_current || !l.destroy || !l.get_proc)
      throw RenderError(std::string("OSMesa: ") + kName + " lacks an OSMesa 11.2 entry point");
    return l;
  }();
  return lib;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : lib_(osmesa()), buffer_(4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = lib_.create(attribs, nullptr);
    if (!context_) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
    if (!lib_.make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      lib_.destroy(context_);
      throw RenderError("OSMesa: cannot make the context current");
    }
  }
  ~OsMesaContext() override { lib_.destroy(context_); }
  void* proc(const char* name) override { return reinterpret_cast<void*>(lib_.get_proc(name)); }
  std::string backend() const override { return "osmesa"; }

 private:
  const OsMesaLibrary& lib_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace pcphong

#endif  // PCPHONG_HAVE_OSMESA
