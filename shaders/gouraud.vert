// pcphong's Gouraud vertex shader, the Mesa twin of the CPU's `gouraud` model: phong.vert's
// transform, then the lighting (phong_lighting.glsl, pasted where LIGHTING stands) at the vertex,
// for the front face and, for a double-sided material, the back face (glTF 2.0 spec. 3.9.2: the
// reversed normal); the fragment shader picks one by gl_FrontFacing. The colours are
// interpolated `smooth` (perspective-correct), as GL interpolates any varying. The CPU twin is
// src/cpu/vertex_lighting.cpp.
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model_view;
uniform mat4 u_mvp;
uniform mat3 u_normal_matrix;
uniform bool u_double_sided;

LIGHTING

smooth out vec3 v_front;  // lit colour of the front face
smooth out vec3 v_back;   // of the back face (the front's for a single-sided material)

void main() {
  vec4 p = vec4(a_position, 1.0);
  vec3 position = (u_model_view * p).xyz;
  vec3 n = normalize(u_normal_matrix * a_normal);
  v_front = phong_lighting(n, position);
  v_back = u_double_sided ? phong_lighting(-n, position) : v_front;
  gl_Position = u_mvp * p;
}
