// pcphong reference fragment shader: Phong shading, the lighting (phong_lighting.glsl, pasted
// where LIGHTING stands) at every pixel, from the interpolated normal and eye position.
#version 330 core
INTERP in vec3 v_normal;
INTERP in vec3 v_position;
#ifdef MATERIAL_INPUTS
// The base colour per pixel: factor * texture * vertex colour (glTF 2.0 spec. 3.9.2), and the
// Phong coefficients from it by lighting.h's mapping, operation for operation as
// cpu/shade_textured.cpp computes them. A draw without a texture binds a 1x1 white one (1.0
// exactly), without vertex colours a constant white attribute.
INTERP in vec2 v_texcoord;
INTERP in vec4 v_color;
uniform sampler2D u_base_color_texture;  // GL_SRGB8_ALPHA8
uniform vec4 u_base_color_factor;
uniform float u_metallic;                // clamped to [0, 1]
uniform float u_one_minus_metallic;      // 1 - metallic, rounded on the CPU
uniform vec3 u_dielectric_specular;      // 0.04 (1 - metallic), rounded on the CPU
uniform float u_alpha_cutoff;            // alphaMode MASK's cutoff, -1 for none (glTF 2.0 spec. 3.9.4)
vec3 g_ambient, g_diffuse, g_specular;
#define MATERIAL_AMBIENT g_ambient
#define MATERIAL_DIFFUSE g_diffuse
#define MATERIAL_SPECULAR g_specular
#endif

uniform bool u_double_sided;
uniform uint u_instance;

LIGHTING

layout(location = 0) out vec4 o_color;
#ifdef PRIMITIVE_ID
// Which triangle won the pixel, for the harness's classification of differences, into a second
// (integer) target. No part of the colour depends on it. Defined only when the harness asks:
// softpipe draws nothing at all from a shader that reads gl_PrimitiveID (Mesa 22.3.6).
layout(location = 1) out uvec2 o_primitive;
#endif

void main() {
#ifdef MATERIAL_INPUTS
  vec4 base = (u_base_color_factor * texture(u_base_color_texture, v_texcoord)) * v_color;
  if (base.a < u_alpha_cutoff) discard;
  g_ambient = 0.05 * base.rgb;
  g_diffuse = base.rgb * u_one_minus_metallic;
  g_specular = u_dielectric_specular + base.rgb * u_metallic;
#endif
  vec3 n = normalize(v_normal);
  // glTF 2.0 spec. 3.9.2: back faces of double-sided materials use the reversed normal.
  if (u_double_sided && !gl_FrontFacing) n = -n;
  o_color = vec4(phong_lighting(n, v_position), 1.0);
#ifdef PRIMITIVE_ID
  o_primitive = uvec2(uint(gl_PrimitiveID), u_instance);
#endif
}
