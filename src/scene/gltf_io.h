// glTF 2.0 in and out. The only file that includes tiny_gltf.h is gltf_io.cpp.
#pragma once
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scene.h"

namespace pcphong {

// A scene file that cannot be read. what() is one line: "FILE: cause".
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Loads a .gltf or .glb file into a Scene. Applies sparse accessors, byteStride, every index type,
// strips and fans; skips points and lines with one warning; makes flat normals for primitives
// without NORMAL (glTF 2.0 spec. 3.7.2.1); reads KHR_lights_punctual from node extensions.
// Every size in the file is checked against its buffer before it is used. Throws SceneError.
Scene load_gltf(const std::string& path);

// An image's level 0 as PNG bytes (io/texture_files.h, png_of), for the writers below; an image
// that still holds its file's bytes is written as they are.
using ImageEncoder = std::function<std::vector<std::uint8_t>(const MipLevel&)>;

// Writes the scene as FILE.gltf plus FILE.bin beside it; load_gltf (then decode_scene_images)
// reads it back identically: images go into the .bin as PNG, and their mip chains are built again
// by the same rule. Throws SceneError when a file cannot be written, or an image needs `encode`
// and none is given.
void save_gltf(const Scene& scene, const std::string& path, const ImageEncoder& encode = {});
// The same as one self-contained .glb (JSON chunk, then the BIN chunk).
void save_glb(const Scene& scene, const std::string& path, const ImageEncoder& encode = {});

}  // namespace pcphong
