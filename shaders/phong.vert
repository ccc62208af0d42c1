// pcphong reference vertex shader. INTERP is replaced by "smooth" or "noperspective" when the
// program is compiled (reference/gl_renderer.cpp). The CPU twin is src/cpu/transform.cpp.
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model_view;   // float, rounded from the double product on the CPU
uniform mat4 u_mvp;          // projection * model_view, rounded from double
uniform mat3 u_normal_matrix;

INTERP out vec3 v_normal;    // eye space, not normalized
INTERP out vec3 v_position;  // eye space

void main() {
  vec4 p = vec4(a_position, 1.0);
  v_position = (u_model_view * p).xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_mvp * p;
}
