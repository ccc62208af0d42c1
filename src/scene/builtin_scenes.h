// The scenes pcphong ships: generated here, so the repository holds no third-party data. Each
// stresses perspective in its own way (docs/usage.md, "Built-in scenes").
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace pcphong {

struct BuiltinScene {
  std::string name;
  std::string description;
  std::function<Scene()> make;
  // Part of `builtin`, the set every gate and conform run draws; false: drawn by name only, until
  // the harness classifies and bounds what it adds (the textured scenes: docs/textures.md).
  bool in_builtin_set = true;
};

const std::vector<BuiltinScene>& builtin_scenes();
// nullptr when no built-in scene has that name.
const BuiltinScene* find_builtin_scene(const std::string& name);

// One lit sphere filling the middle of its camera's view, tessellated into about `triangles`
// triangles (within a few percent), for sweeps over triangle count at a fixed pixel count
// (pcphong scaling).
Scene sphere_of_triangles(int triangles);

}  // namespace pcphong
