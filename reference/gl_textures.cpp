#include "reference/gl_textures.h"

#include <glm/gtc/type_ptr.hpp>

namespace pcphong {
namespace {

// Every level of the chain pcphong built (scene/mipmap.h), as GL_SRGB8_ALPHA8 for the base colour
// and emissive slots and GL_RGBA8 for the others (glTF 2.0 spec. 3.9). Null: the 1x1 white
// texture of a slot not read.
GLuint upload_texture(const GlFunctions& gl, const TextureImage* image, bool srgb) {
  static const TextureImage white{"white", {MipLevel{1, 1, {255, 255, 255, 255}}}, {}};
  if (!image) image = &white;
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t l = 0; l < image->levels.size(); ++l) {
    const MipLevel& level = image->levels[l];
    gl.TexImage2D(GL_TEXTURE_2D, GLint(l), srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   level.rgba.data());
  }
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(image->levels.size()) - 1);
  return t;
}

GLint gl_wrap(Wrap w) {
  return w == Wrap::Repeat ? GL_REPEAT : w == Wrap::ClampToEdge ? GL_CLAMP_TO_EDGE : GL_MIRRORED_REPEAT;
}
GLint gl_min_filter(const Sampler& s) {
  const bool linear = s.min == Filter::Linear;
  switch (s.mip) {
    case MipFilter::None: return linear ? GL_LINEAR : GL_NEAREST;
    case MipFilter::Nearest: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::Linear: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

}  // namespace

void set_material_inputs(const GlFunctions& gl, GLuint program, const MaterialInputs& in, const TextureSet& textures) {
  auto loc = [&](GLuint p, const char* name) { return gl.GetUniformLocation(p, name); };
  static const char* const names[kTextureSlots] = {"u_base_color_texture", "u_mr_texture", "u_occlusion_texture",
                                                   "u_emissive_texture", "u_normal_texture"};
  GLint texcoord[kTextureSlots];
  for (int slot = 0; slot < kTextureSlots; ++slot) {
    const InputTexture& t = in.textures[slot];
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + slot));
    gl.BindTexture(GL_TEXTURE_2D, textures.at(t.image, slot_is_srgb(slot)));
    const Sampler s = t.image ? t.sampler : Sampler{};
    const GLuint sampler = textures.samplers[std::size_t(slot)];
    gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_S, gl_wrap(s.wrap_s));
    gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_T, gl_wrap(s.wrap_t));
    gl.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, s.mag == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    gl.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, gl_min_filter(s));
    gl.BindSampler(GLuint(slot), sampler);
    gl.Uniform1i(loc(program, names[slot]), slot);
    texcoord[slot] = t.texcoord;
  }
  gl.Uniform1iv(loc(program, "u_texcoord"), kTextureSlots, texcoord);
  gl.Uniform1i(loc(program, "u_has_mr"), in.textures[kMetallicRoughness].image ? 1 : 0);
  gl.Uniform1i(loc(program, "u_has_occlusion"), in.textures[kOcclusion].image ? 1 : 0);
  gl.Uniform4fv(loc(program, "u_base_color_factor"), 1, glm::value_ptr(in.factor));
  gl.Uniform1f(loc(program, "u_metallic"), in.metallic);
  gl.Uniform1f(loc(program, "u_one_minus_metallic"), in.one_minus_metallic);
  gl.Uniform3fv(loc(program, "u_dielectric_specular"), 1, glm::value_ptr(in.dielectric_specular));
  gl.Uniform1f(loc(program, "u_roughness"), in.roughness);
  gl.Uniform1f(loc(program, "u_occlusion_strength"), in.occlusion_strength);
  gl.Uniform3fv(loc(program, "u_emissive"), 1, glm::value_ptr(in.emissive));
  gl.Uniform1f(loc(program, "u_alpha_cutoff"), in.alpha_cutoff);
  gl.Uniform1i(loc(program, "u_blend"), in.blend ? 1 : 0);
  gl.Uniform1i(loc(program, "u_unlit"), in.unlit ? 1 : 0);
  gl.Uniform1i(loc(program, "u_has_normal_texture"), in.textures[kNormal].image ? 1 : 0);
  gl.Uniform1f(loc(program, "u_normal_scale"), in.normal_scale);
}

TextureSet upload_textures(const GlFunctions& gl, const Scene& scene, const std::vector<MaterialInputs>& draws) {
  TextureSet set;
  set.images = scene.images.data();
  set.textures.assign(2 * (scene.images.size() + 1), 0);
  for (const MaterialInputs& d : draws)
    for (int slot = 0; slot < kTextureSlots; ++slot) {
      const bool srgb = slot_is_srgb(slot);
      const TextureImage* image = d.textures[slot].image;
      GLuint& t = set.textures[set.index(image, srgb)];
      if (!t) t = upload_texture(gl, image, srgb);
    }
  set.samplers.resize(kTextureSlots);
  gl.GenSamplers(kTextureSlots, set.samplers.data());
  return set;
}

void delete_textures(const GlFunctions& gl, const TextureSet& set) {
  for (GLuint t : set.textures)
    if (t) gl.DeleteTextures(1, &t);
  gl.DeleteSamplers(GLsizei(set.samplers.size()), set.samplers.data());
  for (int slot = 0; slot < kTextureSlots; ++slot) gl.BindSampler(GLuint(slot), 0);
}

}  // namespace pcphong
