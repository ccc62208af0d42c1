// The Mesa reference's textures: every mip level pcphong built uploaded as it is (scene/mipmap.h),
// one GL sampler object per texture unit, and a draw's material inputs as the uniforms phong.frag
// reads (MATERIAL_INPUTS).
#pragma once
#include <cstddef>
#include <vector>

#include "core/lighting.h"
#include "core/scene.h"
#include "reference/gl_functions.h"

namespace pcphong {

// The GL textures of a frame: one per image and colour space (sRGB or linear), the 1x1 white
// ones last, and a sampler object per texture unit.
struct TextureSet {
  const TextureImage* images = nullptr;
  std::vector<GLuint> textures;
  std::vector<GLuint> samplers;
  std::size_t index(const TextureImage* image, bool srgb) const {
    const std::size_t n = textures.size() / 2 - 1;  // the scene's images
    return 2 * (image ? std::size_t(image - images) : n) + (srgb ? 1 : 0);
  }
  GLuint at(const TextureImage* image, bool srgb) const { return textures[index(image, srgb)]; }
};

// The textures `draws` read (each slot's image in its slot's colour space, or the white one of a
// slot not read), uploaded before the frame is timed, as the meshes are.
TextureSet upload_textures(const GlFunctions& gl, const Scene& scene, const std::vector<MaterialInputs>& draws);
void delete_textures(const GlFunctions& gl, const TextureSet& set);

// The draw's material inputs as uniforms of `program`, texture slot k bound to unit k with a
// sampler object of its own (two slots may read one image through different samplers).
void set_material_inputs(const GlFunctions& gl, GLuint program, const MaterialInputs& in, const TextureSet& textures);

}  // namespace pcphong
