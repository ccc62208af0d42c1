// What one render looks at: a camera resolved to matrices, and the viewport.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "core/scene.h"

namespace pcphong {

struct ViewportSize {
  int width = 640;
  int height = 480;
};

// glViewport's rectangle inside the framebuffer, in pixels (GL: origin bottom left).
struct ViewportRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Camera choice: -1 = the default camera that frames the scene's bounding box, else an index
// into Scene::cameras.
constexpr int kDefaultCamera = -1;

struct View {
  int camera = kDefaultCamera;
  ViewportSize size;      // the framebuffer
  ViewportRect viewport;  // where the view is drawn in it; the whole framebuffer unless set
  glm::dmat4 view{1.0};        // world to eye
  glm::dmat4 projection{1.0};  // eye to clip (OpenGL conventions, depth range [-1, 1])
  Camera resolved;             // the camera actually used
};

// Where a perspective projection's aspect ratio comes from when a glTF camera gives aspectRatio.
// glTF 2.0 (3.10.3) uses aspectRatio in the projection matrix, and says of a viewport whose aspect
// differs (3.10.1): "client implementations SHOULD NOT crop or perform non-uniform scaling
// ("stretching") to fill the viewport". So by default the viewport's aspect is used and the
// vertical field of view kept (Viewport), as an independent renderer draws the same camera;
// Scene takes aspectRatio as given, stretching the image when the viewport's aspect differs.
enum class CameraAspect { Viewport, Scene };

// Builds the View for a scene, camera and viewport. Throws std::runtime_error for a camera index
// out of range.
// With `viewport` of zero size the view fills the framebuffer.
View make_view(const Scene& scene, int camera, ViewportSize size, ViewportRect viewport = {},
               CameraAspect aspect = CameraAspect::Viewport);

// The perspective projection of glTF 2.0 (spec. 3.10.3): finite, or infinite when zfar == 0.
glm::dmat4 projection_matrix(const Camera& camera, double viewport_aspect);

// A camera that frames the scene's bounding sphere from above and in front, 45° vertical FOV.
Camera default_camera(const Scene& scene);

Bounds world_bounds(const Scene& scene);

}  // namespace pcphong

namespace pcphong {

// The per-draw matrices both renderers use, computed once in double. The float set, rounded from
// the double products, is what the vertex shader receives, so the CPU transform and the shader
// start from the same bits; the double set feeds the CPU's double-precision reference path.
template <class T>
struct DrawMatricesT {
  glm::mat<4, 4, T> model_view;
  glm::mat<4, 4, T> mvp;
  glm::mat<3, 3, T> normal_matrix;  // inverse transpose of the model-view's upper 3x3
  bool mirrored = false;            // negative determinant: the winding flips (glTF 2.0 spec. 3.5.3)
};
using DrawMatrices = DrawMatricesT<float>;

template <class T>
DrawMatricesT<T> draw_matrices_as(const View& view, const Instance& instance);
inline DrawMatrices draw_matrices(const View& view, const Instance& instance) { return draw_matrices_as<float>(view, instance); }

}  // namespace pcphong
