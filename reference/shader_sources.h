#pragma once
namespace pcphong {
// shaders/phong.vert and shaders/phong.frag, with the INTERP qualifier still to be substituted.
extern const char* const kPhongVertexShader;
extern const char* const kPhongFragmentShader;
}  // namespace pcphong
