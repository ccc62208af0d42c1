// The model registry: names on the command line to model objects.
#include "cpu/models/tw_model.h"

#include <cstdlib>

namespace pcphong {

const char* kernel_name(Kernel k) {
  static const char* names[kKernelCount] = {"exact",  "affine", "linear",    "quadratic", "piecewise", "cubic",
                                            "subdiv", "newton", "minimax:2", "minimax:3", "minimax:4", "plane"};
  return names[int(k)];
}

namespace {

// "name:PARAM" -> PARAM, or `fallback` when there is no colon. Throws on a malformed number.
double parameter(const std::string& spec, double fallback) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return fallback;
  const std::string text = spec.substr(colon + 1);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw UnknownModel("model '" + spec + "': '" + text + "' is not a number");
  return v;
}

}  // namespace

std::unique_ptr<TwModel> make_model(const std::string& spec) {
  const std::string base = spec.substr(0, spec.find(':'));
  const bool has_param = spec.find(':') != std::string::npos;
  auto plain = [&](auto make) {
    if (has_param) throw UnknownModel("model '" + base + "' takes no parameter");
    return make();
  };
  if (base == "exact") return plain(make_exact_model);
  if (base == "affine") return plain(make_affine_model);
  if (base == "quadratic") return plain(make_quadratic_model);
  if (base == "piecewise") return plain(make_piecewise_model);
  if (base == "cubic") return plain(make_cubic_model);
  if (base == "newton") return plain(make_newton_model);
  if (base == "plane") return plain([] { return make_plane_model(true); });
  if (base == "gouraud") return plain(make_gouraud_model);
  if (base == "rate") {
    const double n = parameter(spec, 4);
    if (n != 2 && n != 4 && n != 8) throw UnknownModel("model '" + spec + "': N must be 2, 4 or 8");
    return make_rate_model(int(n));
  }
  if (base == "plane-noperspective") return plain([] { return make_plane_model(false); });
  if (base == "subdiv") {
    const double n = parameter(spec, 8);
    if (n < 2 || n > 256 || n != int(n)) throw UnknownModel("model '" + spec + "': N must be a whole number from 2 to 256");
    return make_subdiv_model(int(n));
  }
  if (base == "minimax") {
    const double d = parameter(spec, 3);
    if (d != 2 && d != 3 && d != 4) throw UnknownModel("model '" + spec + "': D must be 2, 3 or 4");
    return make_minimax_model(int(d));
  }
  if (base == "adaptive") {
    const double tol = parameter(spec, 0.5);
    if (!(tol > 0 && tol <= 255)) throw UnknownModel("model '" + spec + "': TOL must be in (0, 255] LSB");
    return make_adaptive_model(tol);
  }
  throw UnknownModel("unknown model '" + spec +
                     "' (known: exact, affine, quadratic, piecewise, cubic, subdiv:N, newton, minimax:D, adaptive[:TOL], plane, plane-noperspective, gouraud, rate:N)");
}

std::vector<std::string> model_names() {
  return {"exact",     "plane",  "affine",    "quadratic", "piecewise",    "cubic",  "subdiv:8",
          "subdiv:16", "newton", "minimax:2", "minimax:3", "adaptive:0.5", "rate:2", "rate:4", "rate:8", "gouraud"};
}

}  // namespace pcphong
