#include "core/plugin_abi.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "core/lighting.h"
#include "core/renderer.h"

namespace pcphong {
namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "mesh arrays are lent to plug-ins as packed floats");
static_assert(sizeof(glm::vec4) == 4 * sizeof(float) && sizeof(Rgba8) == 4, "a frame's colour is read as packed pixels");
static_assert(sizeof(PrimitiveId) == 2 * sizeof(std::uint32_t), "primitive ids are read as pairs of 32-bit words");

template <int N, class M>
void copy_matrix(const M& m, float (&out)[N]) {
  std::memcpy(out, glm::value_ptr(m), sizeof out);
}

void copy3(const glm::vec3& v, float (&out)[3]) { std::memcpy(out, glm::value_ptr(v), sizeof out); }

pcphong_material plugin_material(const PhongMaterial& m) {
  pcphong_material out{};
  copy3(m.ambient, out.ambient);
  copy3(m.diffuse, out.diffuse);
  copy3(m.specular, out.specular);
  out.shininess = m.shininess;
  out.double_sided = m.double_sided ? 1 : 0;
  return out;
}

pcphong_texture_ref plugin_texture_ref(const InputTexture& t, int texture) {
  return {t.image ? texture : -1, std::uint32_t(t.texcoord)};
}

pcphong_material_inputs plugin_material_inputs(const MaterialInputs& in, const Material& m) {
  pcphong_material_inputs out{};
  std::memcpy(out.base_color_factor, glm::value_ptr(in.factor), sizeof out.base_color_factor);
  out.metallic = in.metallic;
  out.one_minus_metallic = in.one_minus_metallic;
  copy3(in.dielectric_specular, out.dielectric_specular);
  out.roughness = in.roughness;
  out.occlusion_strength = in.occlusion_strength;
  copy3(in.emissive, out.emissive);
  out.base_color = plugin_texture_ref(in.textures[kBaseColour], m.base_color_texture.texture);
  out.metallic_roughness = plugin_texture_ref(in.textures[kMetallicRoughness], m.metallic_roughness_texture.texture);
  out.occlusion = plugin_texture_ref(in.textures[kOcclusion], m.occlusion_texture.texture);
  out.emissive_texture = plugin_texture_ref(in.textures[kEmissive], m.emissive_texture.texture);
  out.alpha_cutoff = in.alpha_cutoff;
  out.blend = in.blend ? 1 : 0;
  out.normal_texture = plugin_texture_ref(in.textures[kNormal], m.normal_texture.texture);
  out.normal_scale = in.normal_scale;
  return out;
}

template <class T>
const float* floats_or_null(const std::vector<T>& v, std::size_t vertices) {
  return v.size() == vertices && !v.empty() ? &v.front()[0] : nullptr;
}

// Version 2's parts of the scene: material inputs, textures and their levels.
void add_inputs(const Scene& scene, PluginScene& out) {
  out.mesh_inputs.clear();
  for (const Mesh& m : scene.meshes)
    out.mesh_inputs.push_back({{floats_or_null(m.texcoords[0], m.positions.size()), floats_or_null(m.texcoords[1], m.positions.size())},
                               floats_or_null(m.colors, m.positions.size()), floats_or_null(m.tangents, m.positions.size()),
                               std::uint32_t(m.topology), m.lit ? 0 : 1});
  out.material_inputs.clear();
  for (int i = 0; i <= int(scene.materials.size()); ++i) {  // the last: the default material
    const int index = i < int(scene.materials.size()) ? i : -1;
    const Material m = index >= 0 ? scene.materials[std::size_t(i)] : Material{};
    out.material_inputs.push_back(plugin_material_inputs(material_inputs(scene, index), m));
  }
  out.levels.resize(scene.textures.size());
  out.textures.clear();
  for (std::size_t t = 0; t < scene.textures.size(); ++t) {
    const Texture& texture = scene.textures[t];
    std::vector<pcphong_mip_level>& levels = out.levels[t];
    levels.clear();
    if (texture.image >= 0 && texture.image < int(scene.images.size()))
      for (const MipLevel& l : scene.images[std::size_t(texture.image)].levels)
        levels.push_back({std::uint32_t(l.width), std::uint32_t(l.height), l.rgba.data()});
    const Sampler& s = texture.sampler;
    out.textures.push_back({levels.data(), std::uint32_t(levels.size()), std::uint32_t(s.wrap_s), std::uint32_t(s.wrap_t),
                            std::uint32_t(s.mag), std::uint32_t(s.min), std::uint32_t(s.mip)});
  }
}

pcphong_light plugin_light(const EyeLight& l) {
  pcphong_light out{};
  out.type = l.type;
  copy3(l.position, out.position);
  copy3(l.to_light, out.to_light);
  copy3(l.spot_direction, out.spot_direction);
  copy3(l.color, out.color);
  out.range = l.range;
  out.cos_outer = l.cos_outer;
  out.cos_inner = l.cos_inner;
  return out;
}

pcphong_view plugin_view(const View& view) {
  pcphong_view out{};
  out.width = std::uint32_t(view.size.width);
  out.height = std::uint32_t(view.size.height);
  out.viewport[0] = view.viewport.x;
  out.viewport[1] = view.viewport.y;
  out.viewport[2] = view.viewport.width;
  out.viewport[3] = view.viewport.height;
  std::memcpy(out.view, glm::value_ptr(view.view), sizeof out.view);
  std::memcpy(out.projection, glm::value_ptr(view.projection), sizeof out.projection);
  out.orthographic = view.resolved.projection == Camera::Projection::Orthographic ? 1 : 0;
  return out;
}

[[noreturn]] void bad_frame(const std::string& label, const std::string& what) {
  throw RenderError(label + ": bad frame: " + what);
}

std::string pixel_name(std::size_t i, int width) {
  return "pixel (" + std::to_string(i % std::size_t(width)) + ", " + std::to_string(i / std::size_t(width)) + ")";
}

// Whether every pixel has coverage 0 or 1 (when given), depth in [0, 1], finite float colour and a
// bound >= 0.
bool frame_is_clean(const pcphong_frame& frame, std::size_t n) {
  bool bad = false;
  if (frame.covered)
    for (std::size_t i = 0; i < n; ++i) bad |= frame.covered[i] > 1;
  for (std::size_t i = 0; i < n; ++i) bad |= !(frame.depth[i] >= 0.0f && frame.depth[i] <= 1.0f);
  if (frame.colour_format == PCPHONG_COLOUR_FLOAT) {
    // Not finite: all exponent bits set (Inf, NaN).
    const auto* words = static_cast<const std::uint32_t*>(frame.colour);
    std::uint32_t all_ones = 0;
    for (std::size_t i = 0; i < 4 * n; ++i) all_ones |= (words[i] & 0x7f800000u) == 0x7f800000u;
    bad |= all_ones != 0;
  }
  if (frame.error_bound_lsb)
    for (std::size_t i = 0; i < n; ++i) bad |= !(frame.error_bound_lsb[i] >= 0.0f);
  if (frame.error_bound_lsb && frame.texture_bound_lsb)
    for (std::size_t i = 0; i < n; ++i) bad |= !(frame.texture_bound_lsb[i] >= 0.0f);
  return !bad;
}

void copy_plugin_frame(const pcphong_frame& frame, std::size_t n, bool colour8, Image& image) {
  const bool is_float = frame.colour_format == PCPHONG_COLOUR_FLOAT;
  const auto* rgba = static_cast<const glm::vec4*>(frame.colour);
  const bool to8 = colour8 || !is_float;
  image.resize(int(frame.width), int(frame.height), to8 ? ColourFormat::Unorm8 : ColourFormat::Float);
  if (!is_float)
    std::memcpy(image.rgba8.data(), frame.colour, n * sizeof(Rgba8));
  else if (to8)
    std::transform(rgba, rgba + n, image.rgba8.begin(), [](const glm::vec4& c) { return to_rgba8(c); });
  else
    std::copy(rgba, rgba + n, image.rgba.begin());
  std::copy(frame.depth, frame.depth + n, image.depth.begin());
  image.covered.resize(n);
  if (frame.covered) {
    std::copy(frame.covered, frame.covered + n, image.covered.begin());
  } else if (!is_float || !to8) {
    fill_coverage_from_alpha(image);  // the colour as the plug-in wrote it
  } else {  // its alpha before the conversion to 8 bits, as in the plug-in's own format
    for (std::size_t i = 0; i < n; ++i) image.covered[i] = rgba[i].a > 0.0f;
  }
  image.primitive.clear();
  if (frame.primitive) {
    image.primitive.resize(n);
    std::memcpy(static_cast<void*>(image.primitive.data()), frame.primitive, n * sizeof(PrimitiveId));
  }
  image.error_bound_lsb.clear();
  image.texture_bound_lsb.clear();
  if (frame.error_bound_lsb) image.error_bound_lsb.assign(frame.error_bound_lsb, frame.error_bound_lsb + n);
  if (frame.error_bound_lsb && frame.texture_bound_lsb)
    image.texture_bound_lsb.assign(frame.texture_bound_lsb, frame.texture_bound_lsb + n);
  image.metadata.clear();
  for (const char* const* kv = frame.metadata; kv && kv[0] && kv[1]; kv += 2) image.metadata[kv[0]] = kv[1];
}

}  // namespace

void make_plugin_scene(const Scene& scene, const View& view, PluginScene& out) {
  out.meshes.clear();
  for (const Mesh& m : scene.meshes)
    out.meshes.push_back({m.positions.empty() ? nullptr : &m.positions.front().x,
                          m.normals.empty() ? nullptr : &m.normals.front().x, std::uint32_t(m.positions.size()),
                          m.indices.data(), std::uint32_t(m.indices.size())});
  out.materials.clear();
  for (const Material& m : scene.materials) out.materials.push_back(plugin_material(phong_material(m)));
  const std::uint32_t default_material = std::uint32_t(out.materials.size());
  out.materials.push_back(plugin_material(phong_material(Material{})));
  out.instances.clear();
  for (const Instance& inst : scene.instances) {
    const DrawMatrices d = draw_matrices(view, inst);
    const int material = scene.meshes[std::size_t(inst.mesh)].material;
    pcphong_instance pi{};
    pi.mesh = std::uint32_t(inst.mesh);
    pi.material = material >= 0 && material < int(scene.materials.size()) ? std::uint32_t(material) : default_material;
    copy_matrix(d.model_view, pi.model_view);
    copy_matrix(d.mvp, pi.mvp);
    copy_matrix(d.normal_matrix, pi.normal_matrix);
    pi.mirrored = d.mirrored ? 1 : 0;
    std::memcpy(pi.world, glm::value_ptr(inst.world), sizeof pi.world);
    out.instances.push_back(pi);
  }
  out.lights.clear();
  for (const EyeLight& l : eye_lights(scene, view.view)) out.lights.push_back(plugin_light(l));
  add_inputs(scene, out);
  out.scene = {out.meshes.data(),    std::uint32_t(out.meshes.size()),    out.instances.data(),
               std::uint32_t(out.instances.size()), out.materials.data(), std::uint32_t(out.materials.size()),
               out.lights.data(),    std::uint32_t(out.lights.size()),    plugin_view(view),
               scene.name.c_str(), out.mesh_inputs.data(), out.material_inputs.data(), out.textures.data(),
               std::uint32_t(out.textures.size())};
}

View view_of(const pcphong_view& v) {
  View view;
  view.size = {int(v.width), int(v.height)};
  view.viewport = {v.viewport[0], v.viewport[1], v.viewport[2], v.viewport[3]};
  view.view = glm::make_mat4(v.view);
  view.projection = glm::make_mat4(v.projection);
  view.resolved.projection = v.orthographic ? Camera::Projection::Orthographic : Camera::Projection::Perspective;
  return view;
}

void read_plugin_frame(const pcphong_frame& frame, const pcphong_view& view, bool colour8, const std::string& label,
                       Image& image) {
  if (frame.width != view.width || frame.height != view.height)
    bad_frame(label, std::to_string(frame.width) + "x" + std::to_string(frame.height) + " for a " +
                         std::to_string(view.width) + "x" + std::to_string(view.height) + " view");
  if (frame.colour_format != PCPHONG_COLOUR_FLOAT && frame.colour_format != PCPHONG_COLOUR_UNORM8)
    bad_frame(label, "unknown colour format " + std::to_string(frame.colour_format));
  if (!frame.colour || !frame.depth) bad_frame(label, "no colour or depth array");
  const int width = int(frame.width);
  const std::size_t n = std::size_t(frame.width) * frame.height;
  const bool is_float = frame.colour_format == PCPHONG_COLOUR_FLOAT;
  const auto* rgba = static_cast<const glm::vec4*>(frame.colour);
  // Checked before anything is written, so that a bad frame leaves `image` as it was: first a
  // pass without branches (it vectorises; the frame is read at every render, the built-in
  // renderer's too), then, if it found anything, the first bad pixel named.
  if (frame_is_clean(frame, n)) return copy_plugin_frame(frame, n, colour8, image);
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.covered && frame.covered[i] > 1) bad_frame(label, pixel_name(i, width) + ": coverage " + std::to_string(frame.covered[i]) + ", not 0 or 1");
    if (!(frame.depth[i] >= 0.0f && frame.depth[i] <= 1.0f)) bad_frame(label, pixel_name(i, width) + ": depth " + std::to_string(frame.depth[i]) + " outside [0, 1]");
    if (is_float && !(std::isfinite(rgba[i].r) && std::isfinite(rgba[i].g) && std::isfinite(rgba[i].b) && std::isfinite(rgba[i].a)))
      bad_frame(label, pixel_name(i, width) + ": colour is not finite");
    if (frame.error_bound_lsb && !(frame.error_bound_lsb[i] >= 0.0f))
      bad_frame(label, pixel_name(i, width) + ": error bound " + std::to_string(frame.error_bound_lsb[i]) + " is not >= 0");
    if (frame.error_bound_lsb && frame.texture_bound_lsb && !(frame.texture_bound_lsb[i] >= 0.0f))
      bad_frame(label, pixel_name(i, width) + ": texture bound " + std::to_string(frame.texture_bound_lsb[i]) + " is not >= 0");
  }
  bad_frame(label, "a fault frame_is_clean found and the pixel loop did not");  // the two checks disagree
}

}  // namespace pcphong
