#include "core/scene_wire.h"

#include <cstring>

namespace pcphong {
namespace {

using nlohmann::json;

template <class T>
json bytes(const std::vector<T>& v) {
  std::vector<std::uint8_t> b(v.size() * sizeof(T));
  if (!b.empty()) std::memcpy(b.data(), v.data(), b.size());
  return json::binary(std::move(b));
}

template <class T>
std::vector<T> from_bytes(const json& j) {
  const auto& b = j.get_binary();
  if (b.size() % sizeof(T)) throw std::runtime_error("scene message: an array of " + std::to_string(b.size()) + " bytes");
  std::vector<T> v(b.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), b.data(), b.size());
  return v;
}

template <class M>
json matrix(const M& m) {
  json a = json::array();
  for (int c = 0; c < m.length(); ++c)
    for (int r = 0; r < m[c].length(); ++r) a.push_back(m[c][r]);
  return a;
}

template <class M>
M matrix_from(const json& a) {
  M m;
  std::size_t i = 0;
  for (int c = 0; c < m.length(); ++c)
    for (int r = 0; r < m[c].length(); ++r) m[c][r] = a.at(i++).get<typename M::value_type>();
  return m;
}

template <class V>
json vec(const V& v) {
  json a = json::array();
  for (int i = 0; i < v.length(); ++i) a.push_back(v[i]);
  return a;
}

template <class V>
V vec_from(const json& a) {
  V v;
  for (int i = 0; i < v.length(); ++i) v[i] = a.at(std::size_t(i)).get<typename V::value_type>();
  return v;
}

json ref(const TextureRef& r) { return json::array({r.texture, r.texcoord}); }
TextureRef ref_from(const json& a) { return {a.at(0).get<int>(), a.at(1).get<int>()}; }

json camera_json(const Camera& c) {
  return {{"name", c.name}, {"ortho", c.projection == Camera::Projection::Orthographic},
          {"yfov", c.yfov}, {"aspect", c.aspect}, {"znear", c.znear}, {"zfar", c.zfar}, {"xmag", c.xmag},
          {"ymag", c.ymag}, {"world", matrix(c.world)}};
}

Camera camera_from(const json& j) {
  Camera c;
  c.name = j.at("name");
  c.projection = j.at("ortho").get<bool>() ? Camera::Projection::Orthographic : Camera::Projection::Perspective;
  c.yfov = j.at("yfov"), c.aspect = j.at("aspect"), c.znear = j.at("znear"), c.zfar = j.at("zfar");
  c.xmag = j.at("xmag"), c.ymag = j.at("ymag");
  c.world = matrix_from<glm::dmat4>(j.at("world"));
  return c;
}

}  // namespace

json scene_to_json(const Scene& s) {
  json meshes = json::array(), instances = json::array(), materials = json::array(), lights = json::array(),
       cameras = json::array();
  for (const Mesh& m : s.meshes)
    meshes.push_back({{"name", m.name}, {"positions", bytes(m.positions)}, {"normals", bytes(m.normals)},
                      {"indices", bytes(m.indices)}, {"material", m.material}, {"texcoords0", bytes(m.texcoords[0])},
                      {"texcoords1", bytes(m.texcoords[1])}, {"colors", bytes(m.colors)},
                      {"tangents", bytes(m.tangents)}, {"topology", int(m.topology)}, {"lit", m.lit}});
  json images = json::array(), textures = json::array();
  for (const TextureImage& image : s.images) {
    json levels = json::array();
    for (const MipLevel& l : image.levels) levels.push_back({{"width", l.width}, {"height", l.height}, {"rgba", bytes(l.rgba)}});
    images.push_back({{"name", image.name}, {"levels", levels}});
  }
  for (const Texture& t : s.textures)
    textures.push_back({{"image", t.image}, {"wrap_s", int(t.sampler.wrap_s)}, {"wrap_t", int(t.sampler.wrap_t)},
                        {"mag", int(t.sampler.mag)}, {"min", int(t.sampler.min)}, {"mip", int(t.sampler.mip)}});
  for (const Instance& i : s.instances) instances.push_back({{"mesh", i.mesh}, {"world", matrix(i.world)}});
  for (const Material& m : s.materials)
    materials.push_back({{"name", m.name}, {"base_color", vec(m.base_color)}, {"metallic", m.metallic},
                         {"roughness", m.roughness}, {"double_sided", m.double_sided}, {"base_alpha", m.base_alpha},
                         {"base_texture", ref(m.base_color_texture)}, {"mr_texture", ref(m.metallic_roughness_texture)},
                         {"occlusion_texture", ref(m.occlusion_texture)}, {"occlusion_strength", m.occlusion_strength},
                         {"emissive", vec(m.emissive)}, {"emissive_texture", ref(m.emissive_texture)},
                         {"alpha_mode", int(m.alpha_mode)}, {"alpha_cutoff", m.alpha_cutoff},
                         {"normal_texture", ref(m.normal_texture)}, {"normal_scale", m.normal_scale}});
  for (const Light& l : s.lights)
    lights.push_back({{"type", int(l.type)}, {"color", vec(l.color)}, {"intensity", l.intensity},
                      {"position", vec(l.position)}, {"direction", vec(l.direction)}, {"range", l.range},
                      {"inner_cone", l.inner_cone}, {"outer_cone", l.outer_cone}});
  for (const Camera& c : s.cameras) cameras.push_back(camera_json(c));
  return {{"name", s.name}, {"meshes", meshes}, {"instances", instances}, {"materials", materials},
          {"images", images}, {"textures", textures}, {"lights", lights}, {"cameras", cameras}, {"warnings", s.warnings}};
}

Scene scene_from_json(const json& j) try {
  Scene s;
  s.name = j.at("name");
  for (const json& j_mesh : j.at("meshes")) {
    Mesh& m = s.meshes.emplace_back();
    m.name = j_mesh.at("name");
    m.positions = from_bytes<glm::vec3>(j_mesh.at("positions"));
    m.normals = from_bytes<glm::vec3>(j_mesh.at("normals"));
    m.indices = from_bytes<std::uint32_t>(j_mesh.at("indices"));
    m.material = j_mesh.at("material");
    m.texcoords[0] = from_bytes<glm::vec2>(j_mesh.at("texcoords0"));
    m.texcoords[1] = from_bytes<glm::vec2>(j_mesh.at("texcoords1"));
    m.colors = from_bytes<glm::vec4>(j_mesh.at("colors"));
    m.tangents = from_bytes<glm::vec4>(j_mesh.at("tangents"));
    const int topology = j_mesh.at("topology");
    if (topology < 0 || topology > int(Topology::Points)) throw std::runtime_error("unknown topology");
    m.topology = Topology(topology);
    m.lit = j_mesh.at("lit");
  }
  for (const json& j_image : j.at("images")) {
    TextureImage& image = s.images.emplace_back();
    image.name = j_image.at("name");
    for (const json& l : j_image.at("levels"))
      image.levels.push_back({l.at("width"), l.at("height"), from_bytes<std::uint8_t>(l.at("rgba"))});
  }
  for (const json& t : j.at("textures"))
    s.textures.push_back({t.at("image"), Sampler{Wrap(t.at("wrap_s").get<int>()), Wrap(t.at("wrap_t").get<int>()),
                                                 Filter(t.at("mag").get<int>()), Filter(t.at("min").get<int>()),
                                                 MipFilter(t.at("mip").get<int>())}});
  for (const json& i : j.at("instances")) s.instances.push_back({i.at("mesh"), matrix_from<glm::dmat4>(i.at("world"))});
  for (const json& j_material : j.at("materials")) {
    Material& m = s.materials.emplace_back();
    m.name = j_material.at("name");
    m.base_color = vec_from<glm::vec3>(j_material.at("base_color"));
    m.metallic = j_material.at("metallic"), m.roughness = j_material.at("roughness");
    m.double_sided = j_material.at("double_sided"), m.base_alpha = j_material.at("base_alpha");
    m.base_color_texture = ref_from(j_material.at("base_texture"));
    m.metallic_roughness_texture = ref_from(j_material.at("mr_texture"));
    m.occlusion_texture = ref_from(j_material.at("occlusion_texture"));
    m.occlusion_strength = j_material.at("occlusion_strength");
    m.emissive = vec_from<glm::vec3>(j_material.at("emissive"));
    m.emissive_texture = ref_from(j_material.at("emissive_texture"));
    m.alpha_mode = Material::AlphaMode(j_material.at("alpha_mode").get<int>());
    m.alpha_cutoff = j_material.at("alpha_cutoff");
    m.normal_texture = ref_from(j_material.at("normal_texture"));
    m.normal_scale = j_material.at("normal_scale");
  }
  for (const json& l : j.at("lights")) {
    Light L;
    L.type = Light::Type(l.at("type").get<int>());
    L.color = vec_from<glm::vec3>(l.at("color")), L.intensity = l.at("intensity");
    L.position = vec_from<glm::dvec3>(l.at("position")), L.direction = vec_from<glm::dvec3>(l.at("direction"));
    L.range = l.at("range"), L.inner_cone = l.at("inner_cone"), L.outer_cone = l.at("outer_cone");
    s.lights.push_back(L);
  }
  for (const json& c : j.at("cameras")) s.cameras.push_back(camera_from(c));
  s.warnings = j.at("warnings").get<std::vector<std::string>>();
  return s;
} catch (const json::exception& e) {
  throw std::runtime_error(std::string("scene message: ") + e.what());
}

json view_to_json(const View& v) {
  return {{"camera", v.camera}, {"size", {v.size.width, v.size.height}},
          {"viewport", {v.viewport.x, v.viewport.y, v.viewport.width, v.viewport.height}},
          {"view", matrix(v.view)}, {"projection", matrix(v.projection)}, {"resolved", camera_json(v.resolved)}};
}

View view_from_json(const json& j) {
  View v;
  v.camera = j.at("camera");
  v.size = {j.at("size").at(0), j.at("size").at(1)};
  const json& r = j.at("viewport");
  v.viewport = {r.at(0), r.at(1), r.at(2), r.at(3)};
  v.view = matrix_from<glm::dmat4>(j.at("view"));
  v.projection = matrix_from<glm::dmat4>(j.at("projection"));
  v.resolved = camera_from(j.at("resolved"));
  return v;
}

json options_to_json(const RenderOptions& o) {
  return {{"model", o.model}, {"exact_edges", o.exact_edges}, {"double", o.precision == Precision::Double},
          {"threads", o.threads}, {"record_bounds", o.record_bounds}, {"record_primitives", o.record_primitives},
          {"colour8", o.colour8}, {"interp", interp_name(o.interp)}, {"backend", o.backend}, {"driver", o.driver},
          {"renderer_options", o.renderer_options}};
}

RenderOptions options_from_json(const json& j) {
  RenderOptions o;
  o.model = j.at("model");
  o.exact_edges = j.at("exact_edges");
  o.precision = j.at("double").get<bool>() ? Precision::Double : Precision::Float;
  o.threads = j.at("threads"), o.record_bounds = j.at("record_bounds");
  o.record_primitives = j.at("record_primitives"), o.colour8 = j.at("colour8");
  if (!parse_interp(j.at("interp"), o.interp)) throw std::runtime_error("options message: unknown interp");
  o.backend = j.at("backend"), o.driver = j.at("driver");
  o.renderer_options = j.at("renderer_options").get<std::vector<std::string>>();
  return o;
}

}  // namespace pcphong
