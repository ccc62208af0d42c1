#include "core/view.h"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace pcphong {

void Bounds::add(const glm::dvec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

Bounds world_bounds(const Scene& scene) {
  Bounds b;
  for (const Instance& inst : scene.instances)
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions)
      b.add(glm::dvec3(inst.world * glm::dvec4(glm::dvec3(p), 1.0)));
  return b;
}

glm::dmat4 projection_matrix(const Camera& c, double viewport_aspect) {
  const double aspect = c.aspect > 0.0 ? c.aspect : viewport_aspect;
  glm::dmat4 p(0.0);
  if (c.projection == Camera::Projection::Orthographic) {
    // glTF 2.0 spec. 3.10.3, orthographic.
    const double n = c.znear, f = c.zfar;
    p[0][0] = 1.0 / c.xmag;
    p[1][1] = 1.0 / c.ymag;
    p[2][2] = 2.0 / (n - f);
    p[3][2] = (f + n) / (n - f);
    p[3][3] = 1.0;
    return p;
  }
  const double t = 1.0 / std::tan(0.5 * c.yfov);
  p[0][0] = t / aspect;
  p[1][1] = t;
  p[2][3] = -1.0;
  if (c.zfar > 0.0) {
    p[2][2] = (c.zfar + c.znear) / (c.znear - c.zfar);
    p[3][2] = 2.0 * c.zfar * c.znear / (c.znear - c.zfar);
  } else {  // infinite far plane
    p[2][2] = -1.0;
    p[3][2] = -2.0 * c.znear;
  }
  return p;
}

Camera default_camera(const Scene& scene) {
  Camera c;
  c.name = "default";
  const Bounds b = world_bounds(scene);
  const glm::dvec3 centre = b.empty ? glm::dvec3(0.0) : 0.5 * (b.min + b.max);
  double radius = b.empty ? 1.0 : 0.5 * glm::length(b.max - b.min);
  if (!(radius > 0.0)) radius = 1.0;
  // Far enough that the bounding sphere fits the vertical field of view with a 10 % margin.
  const double distance = 1.1 * radius / std::sin(0.5 * c.yfov);
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.35, 0.45, 1.0));
  const glm::dvec3 eye = centre + distance * dir;
  c.world = glm::inverse(glm::lookAt(eye, centre, glm::dvec3(0, 1, 0)));
  c.znear = distance - 1.2 * radius;
  c.zfar = distance + 1.2 * radius;
  return c;
}

View make_view(const Scene& scene, int camera, ViewportSize size, ViewportRect viewport, CameraAspect aspect) {
  View v;
  v.camera = camera;
  v.size = size;
  v.viewport = viewport.width > 0 && viewport.height > 0 ? viewport : ViewportRect{0, 0, size.width, size.height};
  if (camera == kDefaultCamera) {
    v.resolved = default_camera(scene);
  } else if (camera >= 0 && camera < static_cast<int>(scene.cameras.size())) {
    v.resolved = scene.cameras[camera];
  } else {
    throw std::runtime_error("camera " + std::to_string(camera) + " does not exist (the scene has " +
                             std::to_string(scene.cameras.size()) + ")");
  }
  // glTF camera nodes may carry scale; the view matrix keeps only rotation and translation.
  glm::dmat4 w = v.resolved.world;
  for (int i = 0; i < 3; ++i) {
    const double len = glm::length(glm::dvec3(w[i]));
    if (len > 0.0) w[i] /= len;
  }
  v.view = glm::inverse(w);
  if (aspect == CameraAspect::Viewport) v.resolved.aspect = 0.0;  // 0: the viewport's (scene.h)
  v.projection = projection_matrix(v.resolved, double(v.viewport.width) / double(v.viewport.height));
  return v;
}

}  // namespace pcphong

namespace pcphong {

template <class T>
DrawMatricesT<T> draw_matrices_as(const View& view, const Instance& instance) {
  const glm::dmat4 mv = view.view * instance.world;
  DrawMatricesT<T> d;
  d.model_view = glm::mat<4, 4, T>(mv);
  d.mvp = glm::mat<4, 4, T>(view.projection * mv);
  d.normal_matrix = glm::mat<3, 3, T>(glm::transpose(glm::inverse(glm::dmat3(mv))));
  d.mirrored = glm::determinant(glm::dmat3(instance.world)) < 0.0;
  return d;
}

template DrawMatricesT<float> draw_matrices_as<float>(const View&, const Instance&);
template DrawMatricesT<double> draw_matrices_as<double>(const View&, const Instance&);

}  // namespace pcphong
