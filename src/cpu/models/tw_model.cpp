#include "cpu/models/tw_model.h"

#include <functional>
#include <utility>

namespace pcphong {
namespace {

struct Entry {
  const char* name;
  std::function<std::unique_ptr<TwModel>()> make;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"exact", make_exact_model},
      {"affine", make_affine_model},
  };
  return entries;
}

}  // namespace

std::unique_ptr<TwModel> make_model(const std::string& name) {
  for (const Entry& e : registry())
    if (name == e.name) return e.make();
  std::string known;
  for (const Entry& e : registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw UnknownModel("unknown model '" + name + "' (known: " + known + ")");
}

std::vector<std::string> model_names() {
  std::vector<std::string> out;
  for (const Entry& e : registry()) out.push_back(e.name);
  return out;
}

}  // namespace pcphong
