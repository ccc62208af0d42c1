#include "cpu/transform.h"

namespace pcphong {

template <class T>
Vec4<T> multiply(const glm::mat<4, 4, T>& m, const Vec4<T>& v) {
  Vec4<T> r;
  for (int i = 0; i < 4; ++i) r[i] = ((m[0][i] * v.x + m[1][i] * v.y) + m[2][i] * v.z) + m[3][i] * v.w;
  return r;
}

template <class T>
Vec3<T> multiply(const glm::mat<3, 3, T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = (m[0][i] * v.x + m[1][i] * v.y) + m[2][i] * v.z;
  return r;
}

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
