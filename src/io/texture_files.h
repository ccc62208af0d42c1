// The images of a loaded scene (core/scene.h, TextureImage::encoded), decoded once each into
// RGBA8 and their mip chains (scene/mipmap.h): PNG and JPEG, from files, data URIs or GLB buffer
// views alike (the loader keeps their bytes).
#pragma once
#include <string>

#include "core/scene.h"

namespace pcphong {

// The largest image pcphong decodes: llvmpipe's GL_MAX_TEXTURE_SIZE on a side, and 2^26 pixels
// (256 MiB of RGBA8, 341 MiB with its mip chain) in all.
constexpr int kMaxTextureSide = 16384;
constexpr long long kMaxTexturePixels = 1LL << 26;

// Decodes every image that still holds its file's bytes. A missing, empty, corrupt, unknown or
// too large image throws SceneError "PATH: image N ('NAME'): CAUSE" (the scene is then not to be
// drawn); `path` is the scene file's.
void decode_scene_images(Scene& scene, const std::string& path);

// A level as PNG bytes (for save_gltf and save_glb, scene/gltf_io.h).
std::vector<std::uint8_t> png_of(const MipLevel& level);

}  // namespace pcphong
