#include "cli/worker_frame.h"

#include <unistd.h>

#include <cstring>
#include <type_traits>
#include <utility>

namespace pcphong::cli {

using nlohmann::json;

namespace {

template <class T>
std::size_t byte_size(const FrameArray<T>& v) {
  return v.size() * sizeof(T);
}

// The image's arrays, each with a name.
template <class F>
void for_each_array(Image& image, F&& f) {
  f("rgba", image.rgba), f("rgba8", image.rgba8), f("depth", image.depth), f("covered", image.covered);
  f("bounds", image.error_bound_lsb), f("texture_bounds", image.texture_bound_lsb), f("primitive", image.primitive);
}

// Which arrays a render fills, each n pixels long.
bool array_wanted(const std::string& name, const RenderOptions& o) {
  if (name == "rgba") return !o.colour8;
  if (name == "rgba8") return o.colour8;
  if (name == "bounds" || name == "texture_bounds") return o.record_bounds;
  if (name == "primitive") return o.record_primitives;
  return true;  // depth, covered
}

}  // namespace

// The k-th offered array's file is fds[k].
void offer_frame(Image& frame, const View& view, const RenderOptions& options, json& offer, std::vector<int>& fds) {
  const std::size_t n = std::size_t(view.size.width) * std::size_t(view.size.height);
  offer = json::object();
  for_each_array(frame, [&](const char* name, auto& v) {
    if (!array_wanted(name, options)) return;
    share_array(v, n);
    const SharedBlock block = *shared_block_at(v.data());
    offer[name] = {{"id", block.id}, {"bytes", block.bytes}, {"fd", fds.size()}};
    fds.push_back(block.fd);
  });
}

void adopt_frame(Image& frame, const json& offer, std::vector<int>& fds, AdoptedArrays& adopted) {
  for_each_array(frame, [&](const char* name, auto& v) {
    Adopted& a = adopted[name];
    if (!offer.contains(name)) {
      if (a.at && v.data() == a.at) std::remove_reference_t<decltype(v)>().swap(v);  // not the parent's any more
      a = {};
      return;
    }
    const json& o = offer.at(name);
    const std::size_t k = o.at("fd");
    const int fd = k < fds.size() ? std::exchange(fds[k], -1) : -1;
    if (a.id == o.at("id").get<std::uint64_t>() && a.at && v.data() == a.at) {
      if (fd >= 0) close(fd);
      return;
    }
    if (fd < 0) throw RenderError("worker: no file for the frame's " + std::string(name));
    using Array = std::remove_reference_t<decltype(v)>;
    const std::size_t bytes = o.at("bytes");
    Array fresh;
    {
      AdoptSharedFile adopt(fd, bytes);
      fresh.reserve(bytes / sizeof(typename Array::value_type));
    }
    v.swap(fresh);
    a = {o.at("id").get<std::uint64_t>(), v.data()};
  });
  for (int& fd : fds)
    if (fd >= 0) close(fd), fd = -1;
}

std::vector<std::uint8_t> reply_frame(Image& image, const AdoptedArrays& adopted) {
  json sizes = json::object(), inline_arrays = json::object();
  for_each_array(image, [&](const char* name, const auto& v) {
    sizes[name] = byte_size(v);
    const auto a = adopted.find(name);
    if (v.empty() || (a != adopted.end() && a->second.at && v.data() == a->second.at)) return;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(v.data());
    inline_arrays[name] = json::binary(std::vector<std::uint8_t>(bytes, bytes + byte_size(v)));
  });
  const json reply = {{"width", image.width},   {"height", image.height}, {"unorm8", image.format == ColourFormat::Unorm8},
                      {"metadata", image.metadata}, {"sizes", sizes},       {"inline", inline_arrays}};
  return json::to_cbor(reply);
}

void take_frame(const std::vector<std::uint8_t>& payload, const json& offer, Image& image) {
  const json reply = json::from_cbor(payload);
  image.width = reply.at("width"), image.height = reply.at("height");
  image.format = reply.at("unorm8").get<bool>() ? ColourFormat::Unorm8 : ColourFormat::Float;
  image.metadata = reply.at("metadata").get<std::map<std::string, std::string>>();
  const json& inline_arrays = reply.at("inline");
  std::string copied;  // named in the metadata, so that a copy is seen (it should not happen)
  for (const auto& [name, bytes] : inline_arrays.items()) copied += (copied.empty() ? "" : ",") + name;
  if (!copied.empty()) image.metadata["frame_copied"] = copied;
  for_each_array(image, [&](const char* name, auto& v) {
    using T = typename std::remove_reference_t<decltype(v)>::value_type;
    const std::size_t bytes = reply.at("sizes").at(name);
    if (inline_arrays.contains(name)) {
      const auto& b = inline_arrays.at(name).get_binary();
      if (b.size() != bytes) throw RenderError("worker: a torn frame array " + std::string(name));
      v.resize(bytes / sizeof(T));
      if (bytes) std::memcpy(static_cast<void*>(v.data()), b.data(), bytes);
    } else if (offer.contains(name) && bytes <= byte_size(v)) {
      v.resize(bytes / sizeof(T));  // drawn in place; shrinking writes nothing
    } else if (bytes == 0) {
      v.clear();
    } else {
      throw RenderError("worker: the frame's " + std::string(name) + " is larger than its view");
    }
  });
}

}  // namespace pcphong::cli
