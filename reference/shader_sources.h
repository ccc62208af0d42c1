#pragma once
namespace pcphong {
// shaders/phong.vert and shaders/phong.frag, with the INTERP qualifier and the LIGHTING
// placeholder still to be substituted.
extern const char* const kPhongVertexShader;
extern const char* const kPhongFragmentShader;
// shaders/phong_lighting.glsl: what LIGHTING stands for.
extern const char* const kPhongLighting;
// shaders/gouraud.vert and shaders/gouraud.frag (the lighting at the vertices), LIGHTING likewise.
extern const char* const kGouraudVertexShader;
extern const char* const kGouraudFragmentShader;
}  // namespace pcphong
