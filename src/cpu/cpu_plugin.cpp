#include "cpu/cpu_plugin.h"

#include <cstdio>
#include <new>

#include <glm/gtc/type_ptr.hpp>

#include "core/plugin_abi.h"
#include "cpu/cpu_renderer.h"
#include "cpu/models/tw_model.h"

namespace pcphong {
namespace {

// What one plug-in instance keeps: the renderer (its buffers and threads) and the frame it lends.
struct CpuPlugin {
  CpuRenderer renderer;
  Image frame;
  std::vector<std::string> metadata;
  std::vector<const char*> metadata_pointers;
};

static_assert(sizeof(PrimitiveId) == 2 * sizeof(std::uint32_t), "primitive ids are lent as pairs of 32-bit words");

glm::vec3 vec3_of(const float (&v)[3]) { return {v[0], v[1], v[2]}; }

// What a lent texture slot's image pointer points at: the pipeline reads the texels through the
// draw's TextureView, and MaterialInputs only asks whether a slot is read.
const TextureImage kLentImage{"lent", {}, {}};

// A texture slot of a draw: its sampler and levels, lent on, where the reference names a texture.
void add_texture(const pcphong_scene& s, const pcphong_texture_ref& ref, InputTexture& slot, TextureView& view) {
  slot.texcoord = ref.texcoord == 1 ? 1 : 0;
  if (ref.texture < 0 || std::uint32_t(ref.texture) >= s.texture_count) return;
  const pcphong_texture& t = s.textures[ref.texture];
  if (t.level_count == 0) return;
  slot.sampler = {Wrap(t.wrap_s), Wrap(t.wrap_t), Filter(t.mag_filter), Filter(t.min_filter), MipFilter(t.mip_filter)};
  for (std::uint32_t l = 0; l < t.level_count; ++l)
    view.levels.push_back({int(t.levels[l].width), int(t.levels[l].height), t.levels[l].rgba});
  slot.image = &kLentImage;  // read through `view`; the pointer only says the slot is read
}

// Version 2: the draw's material inputs (renderer_plugin.h, pcphong_material_inputs), its arrays
// and texels lent on.
void add_inputs(const pcphong_scene& s, const pcphong_instance& inst, DrawItem& item) {
  if (!s.mesh_inputs || !s.material_inputs) return;
  const pcphong_mesh_inputs& mesh = s.mesh_inputs[inst.mesh];
  const pcphong_material_inputs& in = s.material_inputs[inst.material];
  if (mesh.topology > PCPHONG_TOPOLOGY_POINTS) throw RenderError("mesh " + std::to_string(inst.mesh) + ": unknown topology");
  item.mesh.topology = Topology(mesh.topology);
  MaterialInputs& m = item.material_inputs;
  const pcphong_texture_ref* refs[kTextureSlots] = {&in.base_color, &in.metallic_roughness, &in.occlusion, &in.emissive_texture,
                                                    &in.normal_texture};
  for (int slot = 0; slot < kTextureSlots; ++slot)
    if (slot != kNormal || mesh.tangents) add_texture(s, *refs[slot], m.textures[slot], item.textures[slot]);
  bool textured = false;
  for (const InputTexture& t : m.textures) textured = textured || t.image;
  if (!textured && !mesh.colors && !(in.alpha_cutoff >= 0.0f) && !in.blend && !mesh.unlit) return;
  const std::uint32_t n = s.meshes[inst.mesh].vertex_count;
  item.inputs = true;
  m.factor = glm::make_vec4(in.base_color_factor);
  m.metallic = in.metallic;
  m.one_minus_metallic = in.one_minus_metallic;
  m.dielectric_specular = vec3_of(in.dielectric_specular);
  m.shininess = item.material.shininess;
  m.roughness = in.roughness;
  m.occlusion_strength = in.occlusion_strength;
  m.emissive = vec3_of(in.emissive);
  m.double_sided = item.material.double_sided;
  m.alpha_cutoff = in.alpha_cutoff;
  m.blend = in.blend != 0;
  m.unlit = mesh.unlit != 0;
  m.normal_scale = in.normal_scale;
  if (m.textures[kNormal].image) {
    item.eye_tangents = eye_tangents(glm::make_mat4(inst.model_view),
                                     {reinterpret_cast<const glm::vec4*>(mesh.tangents), n});
    item.mesh.tangents = item.eye_tangents;
  }
  for (int set = 0; set < 2; ++set)
    if (const float* uv = mesh.texcoords[set]) item.mesh.texcoords[set] = {reinterpret_cast<const glm::vec2*>(uv), n};
  if (mesh.colors) item.mesh.colors = {reinterpret_cast<const glm::vec4*>(mesh.colors), n};
  item.white_vertices = all_white(item.mesh.colors);
}

// The C scene as the pipeline's DrawList: mesh arrays are lent on, not copied.
DrawList draw_list_of(const pcphong_scene& s) {
  DrawList list;
  list.view = view_of(s.view);
  list.orthographic = s.view.orthographic != 0;
  list.items.reserve(s.instance_count);  // an item's mesh.tangents may show its own eye_tangents
  for (std::uint32_t i = 0; i < s.instance_count; ++i) {
    const pcphong_instance& inst = s.instances[i];
    if (inst.mesh >= s.mesh_count || inst.material >= s.material_count) throw RenderError("instance " + std::to_string(i) + " names no mesh or material");
    const pcphong_mesh& m = s.meshes[inst.mesh];
    const auto* positions = reinterpret_cast<const glm::vec3*>(m.positions);
    const auto* normals = reinterpret_cast<const glm::vec3*>(m.normals);
    const pcphong_material& mat = s.materials[inst.material];
    const PhongMaterial material{vec3_of(mat.ambient), vec3_of(mat.diffuse), vec3_of(mat.specular), mat.shininess,
                                 mat.double_sided != 0};
    DrawItem& item = list.items.emplace_back();
    item.mesh.positions = {positions, m.vertex_count};
    item.mesh.normals = {normals, m.vertex_count};
    item.mesh.indices = {m.indices, m.index_count};
    item.world = glm::make_mat4(inst.world);
    item.material = material;
    add_inputs(s, inst, item);
  }
  for (std::uint32_t i = 0; i < s.light_count; ++i) {
    const pcphong_light& l = s.lights[i];
    list.lights.push_back({l.type, vec3_of(l.position), vec3_of(l.to_light), vec3_of(l.spot_direction), vec3_of(l.color),
                           l.range, l.cos_outer, l.cos_inner});
  }
  return list;
}

RenderOptions options_of(const pcphong_request& r) {
  RenderOptions o;
  o.threads = int(r.threads);
  o.colour8 = r.colour_format == PCPHONG_COLOUR_UNORM8;
  o.record_primitives = r.want_primitives != 0;
  o.record_bounds = r.want_error_bounds != 0;
  for (const char* const* kv = r.options; kv && *kv; ++kv) {
    const std::string option = *kv;
    const std::size_t eq = option.find('=');
    const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
    if (key == "model") {
      make_model(value);  // throws for an unknown model
      o.model = value;
    } else if (key == "edges" && (value == "exact" || value == "model")) {
      o.exact_edges = value == "exact";
    } else if (key == "precision" && (value == "float" || value == "double")) {
      o.precision = value == "double" ? Precision::Double : Precision::Float;
    } else {
      throw RenderError("unknown option '" + option + "' (cpu takes model=NAME, edges=exact|model, precision=float|double)");
    }
  }
  return o;
}

// The frame's arrays, lent until the next render or destroy.
void lend_frame(CpuPlugin& p, pcphong_frame& out) {
  const Image& im = p.frame;
  out.width = std::uint32_t(im.width);
  out.height = std::uint32_t(im.height);
  out.colour_format = im.format == ColourFormat::Unorm8 ? PCPHONG_COLOUR_UNORM8 : PCPHONG_COLOUR_FLOAT;
  out.colour = im.format == ColourFormat::Unorm8 ? static_cast<const void*>(im.rgba8.data()) : im.rgba.data();
  out.depth = im.depth.data();
  out.covered = nullptr;  // the alpha is the coverage: pcphong reads it from there (Image::covered)
  out.primitive = im.primitive.empty() ? nullptr : &im.primitive.front().primitive;
  out.error_bound_lsb = im.error_bound_lsb.empty() ? nullptr : im.error_bound_lsb.data();
  out.texture_bound_lsb = im.texture_bound_lsb.empty() ? nullptr : im.texture_bound_lsb.data();
  p.metadata.clear();
  for (const auto& [k, v] : im.metadata) p.metadata.insert(p.metadata.end(), {k, v});
  p.metadata_pointers.clear();
  for (const std::string& s : p.metadata) p.metadata_pointers.push_back(s.c_str());
  p.metadata_pointers.push_back(nullptr);
  out.metadata = p.metadata_pointers.data();
}

void set_error(char* error, std::size_t size, const char* message) {
  if (size) std::snprintf(error, size, "%s", message);
}

// No exception crosses the C boundary: each becomes the call's error message.
int create(void** instance, char* error, std::size_t size) {
  try {
    *instance = new CpuPlugin;
    return 0;
  } catch (const std::exception& e) {
    set_error(error, size, e.what());
    return 1;
  }
}

int render(void* instance, const pcphong_scene* scene, const pcphong_request* request, pcphong_frame* frame, char* error,
           std::size_t size) {
  try {
    CpuPlugin& p = *static_cast<CpuPlugin*>(instance);
    p.renderer.render_list(draw_list_of(*scene), options_of(*request), p.frame);
    lend_frame(p, *frame);
    return 0;
  } catch (const std::bad_alloc&) {
    set_error(error, size, "out of memory");
  } catch (const std::exception& e) {
    set_error(error, size, e.what());
  }
  return 1;
}

void destroy(void* instance) { delete static_cast<CpuPlugin*>(instance); }

constexpr pcphong_renderer_plugin kCpuPlugin{PCPHONG_PLUGIN_ABI_VERSION, "cpu",
                                             "pcphong's scanline rasterizer with a selectable t_w model", create, render,
                                             destroy};

}  // namespace

const pcphong_renderer_plugin* cpu_renderer_plugin() { return &kCpuPlugin; }

std::vector<std::string> cpu_plugin_options(const RenderOptions& o) {
  std::vector<std::string> out{"model=" + o.model, std::string("edges=") + (o.exact_edges ? "exact" : "model"),
                               std::string("precision=") + (o.precision == Precision::Double ? "double" : "float")};
  out.insert(out.end(), o.renderer_options.begin(), o.renderer_options.end());
  return out;
}

}  // namespace pcphong
