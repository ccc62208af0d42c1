#include "analysis/error_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "cpu/models/minimax.h"
#include "cpu/models/polynomial.h"
#include "cpu/models/polynomial_model.h"
#include "cpu/models/tw_model.h"

namespace pcphong {

namespace {

// The raw polynomial family behind a model name, or nullptr.
const PolynomialFamily* family_of(const std::string& name) {
  if (name == "quadratic") return &quadratic_family();
  if (name == "piecewise") return &piecewise_family();
  if (name == "cubic") return &cubic_family();
  if (name == "minimax:2" || name == "minimax:3" || name == "minimax:4") return &minimax_family(name.back() - '0');
  return nullptr;
}

// p_h(t) for any h > 0: the family for max(h, 1/h), reflected when h < 1.
double raw(const PolynomialFamily& f, double t, double h) {
  return h >= 1.0 ? evaluate(f, t, h) : 1.0 - evaluate(f, 1.0 - t, 1.0 / h);
}

}  // namespace

ErrorRow measure_model(const std::string& name, double h, int pixels) {
  const auto model = make_model(name);
  SpanParams s;
  s.count = pixels;
  s.offset0 = 0.0f;
  s.inv_length = 1.0f / float(pixels - 1);
  s.oow_a = 1.0f;
  s.oow_b = float(1.0 / h);
  std::vector<float> tw(static_cast<std::size_t>(pixels));
  const FillResult used = model->fill(s, tw.data());
  const double hh = double(s.oow_a) / double(s.oow_b);  // h as the float span sees it
  ErrorRow r;
  r.model = name;
  r.h = h;
  r.used = kernel_name(used.kernel);
  const PolynomialFamily* family = family_of(name);
  for (int i = 0; i < pixels; ++i) {
    const double t = double(i) / (pixels - 1), exact = exact_tw(t, hh);
    r.rendered_abs = std::max(r.rendered_abs, std::abs(double(tw[std::size_t(i)]) - exact));
    const double p = family ? raw(*family, t, hh) : double(tw[std::size_t(i)]);
    const double e = std::abs(p - exact);
    r.max_abs = std::max(r.max_abs, e);
    if (t > 0) r.max_rel = std::max(r.max_rel, e / exact);
    const double angle = std::abs(std::atan2(p, 1 - p) - std::atan2(exact, 1 - exact)) * 180.0 / M_PI;
    r.max_angle_deg = std::max(r.max_angle_deg, angle);
    // N.L with L = N_l: cos of the normal's angle from (1, 0, 0).
    const double cp = (1 - p) / std::hypot(p, 1 - p), ce = (1 - exact) / std::hypot(exact, 1 - exact);
    r.max_diffuse_lsb = std::max(r.max_diffuse_lsb, 255.0 * std::abs(cp - ce));
  }
  return r;
}

std::vector<PaperClaim> paper_claims() {
  return {{"piecewise", 2, 0.01},   {"piecewise", 3, 0.04}, {"piecewise", 4, 0.08}, {"piecewise", 5, 0.13},
          {"cubic", 2, 0.0064},     {"cubic", 3, 0.029},    {"cubic", 4, 0.063},    {"cubic", 5, 0.106}};
}


namespace {

// printf into a std::string.
template <class... Args>
std::string format(const char* fmt, Args... args) {
  if constexpr (sizeof...(Args) == 0) {
    return fmt;  // nothing to format (and no printf of a format that is not a literal)
  } else {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
  }
}

}  // namespace

std::string error_table_markdown(const std::vector<double>& hs, const std::vector<std::string>& models, int pixels) {
  std::string out;
  const int pixel_count = pixels;
  out += format("Maximal error of each model's t_w against eq. 5 over one span of %d pixels, Z_A = 1, Z_B = h.\n", pixel_count);
  out += format("abs = max|p - t_w|; rel = max|p - t_w|/t_w (t_v > 0); angle = normal swinging 90 degrees;\n");
  out += format("diffuse = 8-bit change of N.L for that normal lit along N_l. For the polynomial models these\n");
  out += format("measure the polynomial itself; 'rendered' is the renderer's abs error and 'used' what it ran at\n");
  out += format("that h (exact where the polynomial cannot follow h, see the README).\n\n");
  out += format("| model | h | abs | rel | angle (deg) | diffuse (LSB) | rendered | used |\n|---|---|---|---|---|---|---|---|\n");
  for (const std::string& m : models)
    for (double h : hs) {
      const ErrorRow r = measure_model(m, h, pixel_count);
      out += format("| %s | %g | %.3g | %.3g | %.3g | %.3g | %.3g | %s |\n", m.c_str(), h, r.max_abs, r.max_rel,
                  r.max_angle_deg, r.max_diffuse_lsb, r.rendered_abs, r.used.c_str());
    }
  out += format("\nThe paper's claims (\"maximal relative error\", measure unstated), checked under each measure:\n\n");
  out += format("| model | h | claimed | abs | holds | rel | holds | angle / 90 deg | holds |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const PaperClaim& c : paper_claims()) {
    const ErrorRow r = measure_model(c.model, c.h, pixel_count);
    const double angle_share = r.max_angle_deg / 90.0;
    auto yes = [&](double v) { return v <= c.claimed ? "yes" : "NO"; };
    out += format("| %s | %g | %.2f %% | %.2f %% | %s | %.2f %% | %s | %.2f %% | %s |\n", c.model.c_str(), c.h, 100 * c.claimed,
                100 * r.max_abs, yes(r.max_abs), 100 * r.max_rel, yes(r.max_rel), 100 * angle_share, yes(angle_share));
  }
  return out;
}

}  // namespace pcphong
