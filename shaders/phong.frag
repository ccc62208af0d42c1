// pcphong reference fragment shader: Phong shading, the lighting (phong_lighting.glsl, pasted
// where LIGHTING stands) at every pixel, from the interpolated normal and eye position.
#version 330 core
INTERP in vec3 v_normal;
INTERP in vec3 v_position;
#ifdef MATERIAL_INPUTS
// The coefficients per pixel from the material's inputs, by lighting.h's mapping (phong_at),
// operation for operation as cpu/shade_inputs.cpp computes them: the base colour factor * texture
// * vertex colour (glTF 2.0 spec. 3.9.2), metallic and roughness from their texture, the ambient
// term scaled by the occlusion texture, the emission added to it. A texture not read is a 1x1
// white one (1.0 exactly); a mesh without vertex colours has a constant white attribute.
INTERP in vec2 v_texcoord0;
INTERP in vec2 v_texcoord1;
INTERP in vec4 v_color;
INTERP in vec4 v_tangent;
uniform sampler2D u_base_color_texture;  // GL_SRGB8_ALPHA8
uniform sampler2D u_mr_texture;          // GL_RGBA8: roughness G, metallic B
uniform sampler2D u_occlusion_texture;   // GL_RGBA8: R
uniform sampler2D u_emissive_texture;    // GL_SRGB8_ALPHA8
uniform sampler2D u_normal_texture;      // GL_RGBA8: a tangent-space normal
uniform int u_texcoord[5];               // the set each of the five reads, 0 or 1
uniform bool u_has_normal_texture;       // a normal texture is read (the mesh has tangents)
uniform float u_normal_scale;
uniform bool u_has_mr;                   // a metallic-roughness texture is read
uniform bool u_has_occlusion;            // an occlusion texture is read
uniform vec4 u_base_color_factor;
uniform float u_metallic;                // clamped to [0, 1]
uniform float u_one_minus_metallic;      // 1 - metallic, rounded on the CPU
uniform vec3 u_dielectric_specular;      // 0.04 (1 - metallic), rounded on the CPU
uniform float u_roughness;               // clamped to [0, 1]
uniform float u_occlusion_strength;
uniform vec3 u_emissive;
uniform float u_alpha_cutoff;            // alphaMode MASK's cutoff, -1 for none (glTF 2.0 spec. 3.9.4)
uniform bool u_blend;                    // alphaMode BLEND: the output's alpha is the base colour's
uniform bool u_unlit;                    // points or lines without normals: the base colour, unlit
vec3 g_ambient, g_diffuse, g_specular;
float g_shininess;
#define MATERIAL_AMBIENT g_ambient
#define MATERIAL_DIFFUSE g_diffuse
#define MATERIAL_SPECULAR g_specular
#define MATERIAL_SHININESS g_shininess
vec2 texcoord(int slot) { return u_texcoord[slot] == 1 ? v_texcoord1 : v_texcoord0; }
#endif
#ifdef LIT_VERTICES
// gouraud with material inputs (phong.vert): v_normal and v_position are the front face's diffuse
// and specular light sums, these the back face's; the pixel's colour is its coefficients times
// them, k_a + k_d L_d + k_s L_s, as rate:N's coarse pixels are (cpu/shade_inputs.cpp). A normal
// texture is not read: the lighting is the vertices'.
INTERP in vec3 v_back_diffuse;
INTERP in vec3 v_back_specular;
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
  vec4 base = (u_base_color_factor * texture(u_base_color_texture, texcoord(0))) * v_color;
  if (base.a < u_alpha_cutoff) discard;
  float metallic = u_metallic, one_minus_metallic = u_one_minus_metallic;
  vec3 dielectric = u_dielectric_specular;
  g_shininess = u_shininess;
  if (u_has_mr) {
    vec4 mr = texture(u_mr_texture, texcoord(1));
    metallic = u_metallic * mr.b;
    one_minus_metallic = 1.0 - metallic;
    dielectric = vec3(0.04) * one_minus_metallic;
    float roughness = u_roughness * mr.g;
    float alpha = roughness * roughness;
    g_shininess = clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 128.0);
  }
  g_ambient = 0.05 * base.rgb;
  if (u_has_occlusion)
    g_ambient = g_ambient * ((1.0 - u_occlusion_strength) + texture(u_occlusion_texture, texcoord(2)).r * u_occlusion_strength);
  g_ambient = g_ambient + u_emissive * texture(u_emissive_texture, texcoord(3)).rgb;
  g_diffuse = base.rgb * one_minus_metallic;
  g_specular = dielectric + base.rgb * metallic;
#endif
  vec3 colour;
#ifdef MATERIAL_INPUTS
  if (u_unlit) colour = base.rgb;
  else
#endif
#ifdef LIT_VERTICES
  {
    bool back = u_double_sided && !gl_FrontFacing;
    vec3 diffuse = back ? v_back_diffuse : v_normal, specular = back ? v_back_specular : v_position;
    colour = (g_ambient + g_diffuse * diffuse) + g_specular * specular;
  }
#else
  {
    vec3 n = normalize(v_normal);
#ifdef MATERIAL_INPUTS
    // glTF 2.0 spec. 3.9.3: the texture's tangent-space normal, turned into the frame of the
    // tangent, the bitangent cross(n, t) w and the normal. Written out as lighting.cpp's
    // normal_mapped computes it, operation for operation.
    if (u_has_normal_texture) {
      vec3 t = normalize(v_tangent.xyz);
      vec3 b = vec3(n.y * t.z - n.z * t.y, n.z * t.x - n.x * t.z, n.x * t.y - n.y * t.x) * v_tangent.w;
      vec3 m = texture(u_normal_texture, texcoord(4)).rgb * 2.0 - 1.0;
      m.x = m.x * u_normal_scale;
      m.y = m.y * u_normal_scale;
      m = normalize(m);
      n = normalize((t * m.x + b * m.y) + n * m.z);
    }
#endif
    // glTF 2.0 spec. 3.9.2: back faces of double-sided materials use the reversed normal (points
    // and lines are front-facing, GL 4.6 core spec. 14.6.1).
    if (u_double_sided && !gl_FrontFacing) n = -n;
    colour = phong_lighting(n, v_position);
  }
#endif
  o_color = vec4(colour, 1.0);
#ifdef MATERIAL_INPUTS
  if (u_blend) o_color.a = base.a;
#endif
#ifdef PRIMITIVE_ID
  o_primitive = uvec2(uint(gl_PrimitiveID), u_instance);
#endif
}
