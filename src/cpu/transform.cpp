#include "cpu/transform.h"

namespace pcphong {

glm::vec4 multiply(const glm::mat4& m, const glm::vec4& v) {
  glm::vec4 r;
  for (int i = 0; i < 4; ++i) r[i] = ((m[0][i] * v.x + m[1][i] * v.y) + m[2][i] * v.z) + m[3][i] * v.w;
  return r;
}

glm::vec3 multiply(const glm::mat3& m, const glm::vec3& v) {
  glm::vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = (m[0][i] * v.x + m[1][i] * v.y) + m[2][i] * v.z;
  return r;
}

ClipVertex transform_vertex(const DrawMatrices& d, const glm::vec3& position, const glm::vec3& normal) {
  const glm::vec4 p(position, 1.0f);
  ClipVertex v;
  v.position = glm::vec3(multiply(d.model_view, p));
  v.normal = multiply(d.normal_matrix, normal);
  v.clip = multiply(d.mvp, p);
  return v;
}

}  // namespace pcphong
