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
#ifdef MATERIAL_INPUTS
// The two sets of texture coordinates the material's textures read (transforms applied by the
// loader; zeros where the mesh has none) and COLOR_0 (a constant white where the mesh has none):
// passed through, interpolated like the normal.
layout(location = 2) in vec2 a_texcoord0;
layout(location = 3) in vec4 a_color;
layout(location = 4) in vec2 a_texcoord1;
// TANGENT (xyz, w the bitangent's sign), into eye space by the model-view matrix as positions'
// directions are (glTF 2.0 spec. 3.7.2.1); (0, 0, 0, 1) where the mesh has none.
layout(location = 5) in vec4 a_tangent;
INTERP out vec2 v_texcoord0;
INTERP out vec2 v_texcoord1;
INTERP out vec4 v_color;
INTERP out vec4 v_tangent;
#endif
#ifdef LIT_VERTICES
// gouraud with material inputs: the light sums at the vertex, for each face (glTF 2.0 spec. 3.9.2,
// the reversed normal for a double-sided material's back face), with the material's exponent:
// v_normal and v_position carry the front face's diffuse and specular sums (phong_lighting with
// coefficients (0, 1, 0) and (0, 0, 1)), these the back face's; phong.frag weighs them by the
// pixel's coefficients. The CPU twin is src/cpu/vertex_lighting.cpp (light_vertex_sums).
INTERP out vec3 v_back_diffuse;
INTERP out vec3 v_back_specular;
uniform bool u_double_sided;
vec3 g_ambient, g_diffuse, g_specular;
#define MATERIAL_AMBIENT g_ambient
#define MATERIAL_DIFFUSE g_diffuse
#define MATERIAL_SPECULAR g_specular
#define MATERIAL_SHININESS u_shininess

LIGHTING

vec3 diffuse_sum(vec3 n, vec3 p) {
  g_ambient = vec3(0.0), g_diffuse = vec3(1.0), g_specular = vec3(0.0);
  return phong_lighting(n, p);
}
vec3 specular_sum(vec3 n, vec3 p) {
  g_ambient = vec3(0.0), g_diffuse = vec3(0.0), g_specular = vec3(1.0);
  return phong_lighting(n, p);
}
#endif

void main() {
  vec4 p = vec4(a_position, 1.0);
  v_position = (u_model_view * p).xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_mvp * p;
#ifdef MATERIAL_INPUTS
  v_texcoord0 = a_texcoord0;
  v_texcoord1 = a_texcoord1;
  v_color = a_color;
  v_tangent = vec4(mat3(u_model_view) * a_tangent.xyz, a_tangent.w);
#endif
#ifdef LIT_VERTICES
  vec3 n = normalize(v_normal), position = v_position;
  v_normal = diffuse_sum(n, position);
  v_position = specular_sum(n, position);
  v_back_diffuse = u_double_sided ? diffuse_sum(-n, position) : v_normal;
  v_back_specular = u_double_sided ? specular_sum(-n, position) : v_position;
#endif
}
