#include "cpu/shading_plan.h"

namespace pcphong {

WindowEnd window_end(const WindowPoints& points, int k, int lights, float* ndl, float* rdv) {
  const std::size_t at = std::size_t(k);
  for (int j = 0; j < lights; ++j) {
    ndl[j] = points.ndl[j][at];
    rdv[j] = points.rdv[j][at];
  }
  const auto v = [&](int i) { return points.varying[i][at]; };
  return {{v(0), v(1), v(2)}, {v(3), v(4), v(5)}, ndl, rdv};
}

}  // namespace pcphong
