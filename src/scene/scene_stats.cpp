#include "scene/scene_stats.h"

#include <algorithm>
#include <limits>

namespace pcphong {

SceneInfo scene_info(const Scene& scene, const View& view) {
  SceneInfo s;
  s.bounds = world_bounds(scene);
  s.eye_depth_min = std::numeric_limits<double>::infinity();
  s.eye_depth_max = 0;
  for (const Instance& inst : scene.instances) {
    const Mesh& m = scene.meshes[inst.mesh];
    const std::size_t primitives = m.indices.size() / std::size_t(vertices_per_primitive(m.topology));
    (m.topology == Topology::Triangles ? s.triangles_drawn : m.topology == Topology::Lines ? s.lines_drawn : s.points_drawn) += primitives;
    s.vertices += m.positions.size();
    const glm::dmat4 mv = view.view * inst.world;
    for (const glm::vec3& p : m.positions) {
      const double z = -(mv * glm::dvec4(glm::dvec3(p), 1.0)).z;
      if (z < view.resolved.znear) ++s.vertices_behind_near;
      if (z > 0) {
        s.eye_depth_min = std::min(s.eye_depth_min, z);
        s.eye_depth_max = std::max(s.eye_depth_max, z);
      }
    }
  }
  if (s.eye_depth_max == 0) s.eye_depth_min = 0;
  return s;
}

}  // namespace pcphong
