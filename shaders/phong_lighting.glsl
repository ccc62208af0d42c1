// The Phong reflection model of src/core/lighting.cpp, operation by operation: shared by
// phong.frag (lit at every pixel) and gouraud.vert (lit at the vertices), where the LIGHTING
// placeholder stands (reference/gl_renderer.cpp). Change one side, change the other.
#define MAX_LIGHTS 8
uniform vec3 u_ambient;
uniform vec3 u_diffuse;
uniform vec3 u_specular;
uniform float u_shininess;
uniform bool u_orthographic;
// The material's coefficients: these uniforms, or per pixel where phong.frag defines them from
// its material inputs.
#ifndef MATERIAL_AMBIENT
#define MATERIAL_AMBIENT u_ambient
#define MATERIAL_DIFFUSE u_diffuse
#define MATERIAL_SPECULAR u_specular
#define MATERIAL_SHININESS u_shininess
#endif

uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];        // 0 directional, 1 point, 2 spot
uniform vec3 u_light_position[MAX_LIGHTS];   // eye space
uniform vec3 u_light_to_light[MAX_LIGHTS];   // eye space, unit (directional)
uniform vec3 u_light_spot_dir[MAX_LIGHTS];   // eye space, unit
uniform vec3 u_light_color[MAX_LIGHTS];      // colour * intensity
uniform float u_light_range[MAX_LIGHTS];     // 0 = infinite
uniform float u_light_cos_outer[MAX_LIGHTS];
uniform float u_light_cos_inner[MAX_LIGHTS];

// n: unit normal (eye space); p: eye-space position.
vec3 phong_lighting(vec3 n, vec3 p) {
  vec3 v = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-p);
  vec3 c = MATERIAL_AMBIENT;
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l = u_light_to_light[i];
    float att = 1.0;
    if (u_light_type[i] != 0) {
      vec3 d = u_light_position[i] - p;
      float dist2 = dot(d, d);
      l = d * (1.0 / sqrt(dist2));
      att = 1.0 / max(dist2, 1e-8);
      if (u_light_range[i] > 0.0) {
        float r = dist2 / (u_light_range[i] * u_light_range[i]);
        float window = clamp(1.0 - r * r, 0.0, 1.0);
        att *= window * window;
      }
      if (u_light_type[i] == 2) {
        float cd = dot(u_light_spot_dir[i], -l);
        float f = clamp((cd - u_light_cos_outer[i]) /
                        max(u_light_cos_inner[i] - u_light_cos_outer[i], 1e-4), 0.0, 1.0);
        att *= f * f;
      }
    }
    float ndl = dot(n, l);
    if (ndl > 0.0) {
      vec3 r = 2.0 * ndl * n - l;
      float rdv = max(dot(r, v), 0.0);
      c += (att * u_light_color[i]) * (MATERIAL_DIFFUSE * ndl + MATERIAL_SPECULAR * pow(rdv, MATERIAL_SHININESS));
    }
  }
  return c;
}
