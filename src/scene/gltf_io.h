// glTF 2.0 in and out. The only file that includes tiny_gltf.h is gltf_io.cpp.
#pragma once
#include <stdexcept>
#include <string>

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

// Writes the scene as FILE.gltf plus FILE.bin beside it; load_gltf reads it back identically.
// Throws SceneError when a file cannot be written.
void save_gltf(const Scene& scene, const std::string& path);
// The same as one self-contained .glb (JSON chunk, then the BIN chunk).
void save_glb(const Scene& scene, const std::string& path);

}  // namespace pcphong
