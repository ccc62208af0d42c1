// pcphong reference fragment shader: Phong shading, the lighting (phong_lighting.glsl, pasted
// where LIGHTING stands) at every pixel, from the interpolated normal and eye position.
#version 330 core
INTERP in vec3 v_normal;
INTERP in vec3 v_position;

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
  vec3 n = normalize(v_normal);
  // glTF 2.0 spec. 3.9.2: back faces of double-sided materials use the reversed normal.
  if (u_double_sided && !gl_FrontFacing) n = -n;
  o_color = vec4(phong_lighting(n, v_position), 1.0);
#ifdef PRIMITIVE_ID
  o_primitive = uvec2(uint(gl_PrimitiveID), u_instance);
#endif
}
