// The Mesa reference renderer (gl_renderer.cpp): OpenGL 3.3 core offscreen through EGL surfaceless
// or OSMesa, llvmpipe or softpipe, drawing the Scene with the GLSL Phong shaders.
#pragma once
#include <memory>

#include "core/renderer.h"

namespace pcphong {

std::unique_ptr<Renderer> make_mesa_renderer();

}  // namespace pcphong
