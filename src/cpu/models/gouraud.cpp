#include "cpu/models/error_bounds.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// Gouraud shading (Gouraud 1971): Phong's lighting (core/lighting.h) at the vertices only, and the
// lit colour interpolated across the triangle perspective-correctly, as GL's `smooth` interpolates
// any varying (GL 4.6 core spec. 14.6.1, eq. 14.9; the vertex stage: cpu/vertex_lighting.h). Its
// varyings come from the triangle's plane equations, as the `plane` model's do, so it equals its
// Mesa twin (shaders/gouraud.vert, `--against gouraud`) on every pixel; against Mesa `smooth` its
// error is Gouraud's own: the far end of the shading trade, one lighting a vertex instead of a
// pixel. fill() gives the t_w the planes are equivalent to (eq. 4), for span statistics.
class Gouraud final : public TwModel {
 public:
  std::string name() const override { return "gouraud"; }
  bool uses_planes() const override { return true; }
  bool lights_vertices() const override { return true; }
  InlineTw inline_tw() const override { return InlineTw::Exact; }
  FillResult fill(const SpanParams& s, float* tw) const override {
    fill_exact(s, tw, 0, s.count);
    return {Kernel::Plane, float_rounding(span_h(s))};
  }
};

}  // namespace

std::unique_ptr<TwModel> make_gouraud_model() { return std::make_unique<Gouraud>(); }

}  // namespace pcphong
