#include "cpu/transform.h"

namespace pcphong {

template <class T>
ClipVertexT<T> transform_vertex(const DrawMatricesT<T>& d, const glm::vec3& position, const glm::vec3& normal) {
  const Vec4<T> p(Vec3<T>(position), T(1));
  ClipVertexT<T> v;
  v.position = Vec3<T>(multiply(d.model_view, p));
  v.normal = multiply(d.normal_matrix, Vec3<T>(normal));
  v.clip = multiply(d.mvp, p);
  return v;
}

template ClipVertexT<float> transform_vertex(const DrawMatricesT<float>&, const glm::vec3&, const glm::vec3&);
template ClipVertexT<double> transform_vertex(const DrawMatricesT<double>&, const glm::vec3&, const glm::vec3&);

}  // namespace pcphong
