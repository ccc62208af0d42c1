// pcphong reference fragment shader: the Phong reflection model of src/core/lighting.cpp,
// operation by operation. Change one, change the other.
#version 330 core
#define MAX_LIGHTS 8
INTERP in vec3 v_normal;
INTERP in vec3 v_position;

uniform vec3 u_ambient;
uniform vec3 u_diffuse;
uniform vec3 u_specular;
uniform float u_shininess;
uniform bool u_double_sided;
uniform bool u_orthographic;

uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];        // 0 directional, 1 point, 2 spot
uniform vec3 u_light_position[MAX_LIGHTS];   // eye space
uniform vec3 u_light_to_light[MAX_LIGHTS];   // eye space, unit (directional)
uniform vec3 u_light_spot_dir[MAX_LIGHTS];   // eye space, unit
uniform vec3 u_light_color[MAX_LIGHTS];      // colour * intensity
uniform float u_light_range[MAX_LIGHTS];     // 0 = infinite
uniform float u_light_cos_outer[MAX_LIGHTS];
uniform float u_light_cos_inner[MAX_LIGHTS];
uniform uint u_instance;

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
  vec3 p = v_position;
  vec3 v = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-p);
  vec3 c = u_ambient;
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
      c += (att * u_light_color[i]) * (u_diffuse * ndl + u_specular * pow(rdv, u_shininess));
    }
  }
  o_color = vec4(c, 1.0);
#ifdef PRIMITIVE_ID
  o_primitive = uvec2(uint(gl_PrimitiveID), u_instance);
#endif
}
