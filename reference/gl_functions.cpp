#include "reference/gl_functions.h"

#include "core/renderer.h"

namespace pcphong {

GlFunctions load_gl_functions(GlContext& context) {
  GlFunctions gl;
#define PCPHONG_GL_LOAD(type, name)                                          \
  gl.name = reinterpret_cast<type>(context.proc("gl" #name));                \
  if (!gl.name) throw RenderError("OpenGL entry point gl" #name " is missing");
  PCPHONG_GL_FUNCTIONS(PCPHONG_GL_LOAD)
#undef PCPHONG_GL_LOAD
  return gl;
}

}  // namespace pcphong
