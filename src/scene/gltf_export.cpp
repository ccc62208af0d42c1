// Writes a Scene as glTF 2.0 (JSON + one .bin) with nlohmann-json, so that tinygltf stays in one
// file (gltf_io.cpp). Every value is written so that load_gltf reads the same Scene back:
// matrices as node matrices, lights on nodes whose -Z column is exactly the light's direction.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "scene/gltf_io.h"

namespace pcphong {
namespace {

using nlohmann::json;

struct BinWriter {
  std::vector<unsigned char> bytes;
  json views = json::array();
  json accessors = json::array();

  int add(const void* data, std::size_t size, int target) {
    while (bytes.size() % 4) bytes.push_back(0);
    const std::size_t offset = bytes.size();
    bytes.resize(offset + size);
    if (size) std::memcpy(bytes.data() + offset, data, size);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}, {"target", target}});
    return int(views.size()) - 1;
  }
  int vec3(const std::vector<glm::vec3>& v, bool with_bounds) {
    json a = {{"bufferView", add(v.data(), v.size() * 12, 34962)}, {"componentType", 5126},
              {"count", v.size()}, {"type", "VEC3"}};
    if (with_bounds && !v.empty()) {
      glm::vec3 lo = v[0], hi = v[0];
      for (const glm::vec3& p : v) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
      a["min"] = {lo.x, lo.y, lo.z};
      a["max"] = {hi.x, hi.y, hi.z};
    }
    accessors.push_back(a);
    return int(accessors.size()) - 1;
  }
  template <class V>
  int floats(const std::vector<V>& v, const char* type) {
    accessors.push_back({{"bufferView", add(v.data(), v.size() * sizeof(V), 34962)}, {"componentType", 5126},
                         {"count", v.size()}, {"type", type}});
    return int(accessors.size()) - 1;
  }
  int indices(const std::vector<std::uint32_t>& v) {
    accessors.push_back({{"bufferView", add(v.data(), v.size() * 4, 34963)}, {"componentType", 5125},
                         {"count", v.size()}, {"type", "SCALAR"}});
    return int(accessors.size()) - 1;
  }
};

json matrix(const glm::dmat4& m) {
  json a = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
  return a;
}

// A rigid frame whose third column is -direction and whose origin is position.
glm::dmat4 light_frame(const Light& l) {
  const glm::dvec3 z = -glm::normalize(l.direction);
  const glm::dvec3 helper = std::abs(z.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x, 0); m[1] = glm::dvec4(y, 0); m[2] = glm::dvec4(-l.direction, 0); m[3] = glm::dvec4(l.position, 1);
  return m;
}

json light_json(const Light& l) {
  const char* type = l.type == Light::Type::Point ? "point" : l.type == Light::Type::Spot ? "spot" : "directional";
  json j = {{"type", type}, {"color", {l.color.r, l.color.g, l.color.b}}, {"intensity", l.intensity}};
  if (l.range > 0.0f) j["range"] = l.range;
  if (l.type == Light::Type::Spot) j["spot"] = {{"innerConeAngle", l.inner_cone}, {"outerConeAngle", l.outer_cone}};
  return j;
}

json camera_json(const Camera& c) {
  if (c.projection == Camera::Projection::Orthographic)
    return {{"type", "orthographic"}, {"orthographic", {{"xmag", c.xmag}, {"ymag", c.ymag}, {"znear", c.znear}, {"zfar", c.zfar}}}};
  json p = {{"yfov", c.yfov}, {"znear", c.znear}};
  if (c.zfar > 0.0) p["zfar"] = c.zfar;
  if (c.aspect > 0.0) p["aspectRatio"] = c.aspect;
  return {{"type", "perspective"}, {"perspective", p}, {"name", c.name}};
}

}  // namespace

namespace {

// glTF 2.0 spec. 5.26: the sampler's GL enums.
json sampler_json(const Sampler& s) {
  auto wrap = [](Wrap w) { return w == Wrap::Repeat ? 10497 : w == Wrap::ClampToEdge ? 33071 : 33648; };
  const bool linear = s.min == Filter::Linear;
  const int min = s.mip == MipFilter::None      ? (linear ? 9729 : 9728)
                  : s.mip == MipFilter::Nearest ? (linear ? 9985 : 9984)
                                                : (linear ? 9987 : 9986);
  return {{"wrapS", wrap(s.wrap_s)}, {"wrapT", wrap(s.wrap_t)}, {"magFilter", s.mag == Filter::Linear ? 9729 : 9728},
          {"minFilter", min}};
}

// Images, textures and samplers (one sampler a texture), each image as PNG in the buffer.
void add_textures(const Scene& scene, const std::string& path, const ImageEncoder& encode, BinWriter& bin, json& doc) {
  json images = json::array(), textures = json::array(), samplers = json::array();
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const TextureImage& image = scene.images[i];
    std::vector<std::uint8_t> bytes = image.encoded;
    if (bytes.empty()) {
      if (!encode || image.levels.empty()) throw SceneError(path + ": image " + std::to_string(i) + " ('" + image.name + "') cannot be encoded");
      bytes = encode(image.levels[0]);
    }
    images.push_back({{"name", image.name}, {"mimeType", "image/png"}, {"bufferView", bin.add(bytes.data(), bytes.size(), 0)}});
    bin.views.back().erase("target");  // an image's view has no vertex or index target
  }
  for (const Texture& t : scene.textures) {
    json texture = {{"sampler", samplers.size()}};
    if (t.image >= 0) texture["source"] = t.image;
    textures.push_back(texture);
    samplers.push_back(sampler_json(t.sampler));
  }
  if (!images.empty()) doc["images"] = images;
  if (!textures.empty()) doc["textures"] = textures, doc["samplers"] = samplers;
}

// The glTF document and its binary buffer; `bin_uri` empty for a GLB's embedded buffer.
std::pair<json, std::vector<unsigned char>> build_document(const Scene& scene, const std::string& bin_uri,
                                                           const std::string& path, const ImageEncoder& encode) {
  BinWriter bin;
  json meshes = json::array(), materials = json::array(), nodes = json::array(), roots = json::array();
  bool emissive_strength_used = false;
  for (const Material& m : scene.materials) {
    json pbr = {{"baseColorFactor", {m.base_color.r, m.base_color.g, m.base_color.b, m.base_alpha}},
                {"metallicFactor", m.metallic}, {"roughnessFactor", m.roughness}};
    auto ref = [](const TextureRef& r) { return json{{"index", r.texture}, {"texCoord", r.texcoord}}; };
    if (m.base_color_texture.texture >= 0) pbr["baseColorTexture"] = ref(m.base_color_texture);
    if (m.metallic_roughness_texture.texture >= 0) pbr["metallicRoughnessTexture"] = ref(m.metallic_roughness_texture);
    json material = {{"name", m.name}, {"doubleSided", m.double_sided}, {"pbrMetallicRoughness", pbr}};
    if (m.occlusion_texture.texture >= 0)
      material["occlusionTexture"] = ref(m.occlusion_texture), material["occlusionTexture"]["strength"] = m.occlusion_strength;
    if (m.emissive_texture.texture >= 0) material["emissiveTexture"] = ref(m.emissive_texture);
    if (m.normal_texture.texture >= 0)
      material["normalTexture"] = ref(m.normal_texture), material["normalTexture"]["scale"] = m.normal_scale;
    // emissiveFactor is at most 1 (glTF 2.0 spec. 5.19): a brighter emission is its largest
    // channel as KHR_materials_emissive_strength.
    const double strength = std::max({1.0, double(m.emissive.r), double(m.emissive.g), double(m.emissive.b)});
    if (m.emissive != glm::vec3(0.0f)) material["emissiveFactor"] = {m.emissive.r / strength, m.emissive.g / strength, m.emissive.b / strength};
    if (strength > 1.0) {
      material["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
      emissive_strength_used = true;
    }
    if (m.alpha_mode == Material::AlphaMode::Mask) material["alphaMode"] = "MASK", material["alphaCutoff"] = m.alpha_cutoff;
    if (m.alpha_mode == Material::AlphaMode::Blend) material["alphaMode"] = "BLEND";
    materials.push_back(material);
  }
  for (const Mesh& m : scene.meshes) {
    // glTF modes POINTS 0, LINES 1, TRIANGLES 4; unlit points and lines have no NORMAL (scene.h).
    const int mode = m.topology == Topology::Points ? 0 : m.topology == Topology::Lines ? 1 : 4;
    json prim = {{"attributes", {{"POSITION", bin.vec3(m.positions, true)}}}, {"indices", bin.indices(m.indices)}, {"mode", mode}};
    if (m.lit) prim["attributes"]["NORMAL"] = bin.vec3(m.normals, false);
    for (int set = 0; set < 2; ++set)
      if (!m.texcoords[set].empty()) prim["attributes"]["TEXCOORD_" + std::to_string(set)] = bin.floats(m.texcoords[set], "VEC2");
    if (!m.colors.empty()) prim["attributes"]["COLOR_0"] = bin.floats(m.colors, "VEC4");
    if (!m.tangents.empty() && m.lit) prim["attributes"]["TANGENT"] = bin.floats(m.tangents, "VEC4");
    if (m.material >= 0) prim["material"] = m.material;
    meshes.push_back({{"name", m.name}, {"primitives", {prim}}});
  }
  auto add_node = [&](json node) { roots.push_back(nodes.size()); nodes.push_back(std::move(node)); };
  for (const Instance& inst : scene.instances) add_node({{"mesh", inst.mesh}, {"matrix", matrix(inst.world)}});
  json cameras = json::array(), lights = json::array();
  for (const Camera& c : scene.cameras) {
    add_node({{"camera", cameras.size()}, {"matrix", matrix(c.world)}});
    cameras.push_back(camera_json(c));
  }
  for (const Light& l : scene.lights) {
    add_node({{"matrix", matrix(light_frame(l))}, {"extensions", {{"KHR_lights_punctual", {{"light", lights.size()}}}}}});
    lights.push_back(light_json(l));
  }
  json doc;
  add_textures(scene, path, encode, bin, doc);
  doc.update({{"asset", {{"version", "2.0"}, {"generator", "pcphong " PCPHONG_VERSION}}},
              {"scene", 0}, {"scenes", {{{"name", scene.name}, {"nodes", roots}}}}, {"nodes", nodes},
              {"meshes", meshes}, {"accessors", bin.accessors}, {"bufferViews", bin.views},
              {"buffers", {{{"byteLength", bin.bytes.size()}}}}});
  if (!bin_uri.empty()) doc["buffers"][0]["uri"] = bin_uri;
  if (!materials.empty()) doc["materials"] = materials;
  if (!cameras.empty()) doc["cameras"] = cameras;
  if (!lights.empty()) {
    doc["extensionsUsed"] = {"KHR_lights_punctual"};
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
  }
  if (emissive_strength_used) doc["extensionsUsed"].push_back("KHR_materials_emissive_strength");
  return {doc, bin.bytes};
}

void put_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

}  // namespace

void save_gltf(const Scene& scene, const std::string& path, const ImageEncoder& encode) {
  namespace fs = std::filesystem;
  const fs::path gltf_path(path);
  const std::string bin_name = gltf_path.stem().string() + ".bin";
  const auto [doc, bytes] = build_document(scene, bin_name, path, encode);
  std::ofstream b(gltf_path.parent_path() / bin_name, std::ios::binary);
  b.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  std::ofstream j(gltf_path);
  j << doc.dump(1) << "\n";
  if (!b || !j) throw SceneError(path + ": cannot write the file");
}

void save_glb(const Scene& scene, const std::string& path, const ImageEncoder& encode) {
  auto [doc, bytes] = build_document(scene, "", path, encode);
  std::string js = doc.dump();
  while (js.size() % 4) js += ' ';
  while (bytes.size() % 4) bytes.push_back(0);
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, std::uint32_t(12 + 8 + js.size() + 8 + bytes.size()));
  put_u32(out, std::uint32_t(js.size()));
  put_u32(out, 0x4E4F534Au);  // JSON
  out += js;
  put_u32(out, std::uint32_t(bytes.size()));
  put_u32(out, 0x004E4942u);  // BIN
  out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::ofstream f(path, std::ios::binary);
  f << out;
  if (!f) throw SceneError(path + ": cannot write the file");
}

}  // namespace pcphong
