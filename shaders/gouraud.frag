// pcphong's Gouraud fragment shader: the interpolated lit colour of the face seen (gouraud.vert).
#version 330 core
smooth in vec3 v_front;
smooth in vec3 v_back;

uniform bool u_double_sided;
uniform uint u_instance;

layout(location = 0) out vec4 o_color;
#ifdef PRIMITIVE_ID
layout(location = 1) out uvec2 o_primitive;  // as in phong.frag
#endif

void main() {
  o_color = vec4(u_double_sided && !gl_FrontFacing ? v_back : v_front, 1.0);
#ifdef PRIMITIVE_ID
  o_primitive = uvec2(uint(gl_PrimitiveID), u_instance);
#endif
}
