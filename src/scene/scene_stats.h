// What `pcphong info` prints about a loaded scene seen from one view.
#pragma once
#include <cstddef>

#include "core/scene.h"
#include "core/view.h"

namespace pcphong {

struct SceneInfo {
  std::size_t triangles_drawn = 0;  // over every instance
  std::size_t lines_drawn = 0, points_drawn = 0;
  std::size_t vertices = 0;
  Bounds bounds;
  double eye_depth_min = 0, eye_depth_max = 0;  // of vertices in front of the eye (Z = -z_eye > 0)
  std::size_t vertices_behind_near = 0;         // Z < znear: their triangles need near clipping
};

SceneInfo scene_info(const Scene& scene, const View& view);

}  // namespace pcphong
