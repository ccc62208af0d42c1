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

void refined_points(int count, const WindowPlan* top, RefinedPoints& out) {
  const int last = count - 1, windows = (last + kTop - 1) / kTop;
  out.pixel.clear();
  out.first.assign(std::size_t(windows), -1);
  for (int k = 0; k < windows; ++k) {
    if (top[k].stride > 0) continue;
    const int p0 = k * kTop, p1 = std::min(p0 + kTop, last);
    out.first[std::size_t(k)] = int(out.pixel.size());
    for (int q = p0; q < p1; q += kWindow) out.pixel.push_back(q);
    out.pixel.push_back(p1);
  }
  out.refined = int(out.pixel.size());
  for (int k = 0; k < windows; ++k) {
    const int stride = top[k].stride, p0 = k * kTop, p1 = std::min(p0 + kTop, last);
    if (stride == 0 || stride == kTop || p0 + stride >= p1) continue;
    out.first[std::size_t(k)] = int(out.pixel.size());
    for (int q = p0 + stride; q < p1; q += stride) out.pixel.push_back(q);
  }
  out.count = int(out.pixel.size());
}

}  // namespace pcphong
