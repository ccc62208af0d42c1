// glTF 2.0 loading and saving with tinygltf 2.7 (the only file that includes it).
// tinygltf parses; this file validates every offset and count before reading a byte, because
// tinygltf does not (ANCHORS.md: its fixed bugs include out-of-bounds reads).
#include "scene/gltf_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

namespace pcphong {
namespace {

// A sparse accessor's byteOffset as a size: tinygltf 2.8 (Debian 12) stores it as an int, 2.9
// (Debian 13) as a size_t; a negative int is read as 0, as before.
template <class T>
std::size_t non_negative(T value) {
  if constexpr (std::is_signed_v<T>) return value < 0 ? 0 : std::size_t(value);
  else return std::size_t(value);
}

namespace fs = std::filesystem;

struct Loader {
  std::string path;
  const tinygltf::Model& model;
  Scene& scene;
  std::set<std::string> warned;
  std::vector<std::vector<int>> meshes_of_gltf_mesh;  // glTF mesh -> Scene::meshes indices

  [[noreturn]] void fail(const std::string& cause) const { throw SceneError(path + ": " + cause); }
  void warn(const std::string& w) {
    if (warned.insert(w).second) scene.warnings.push_back(path + ": " + w);
  }

  // The bytes of one accessor element i, after checking the whole accessor fits its buffer view.
  struct View {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
  };
  View accessor_view(const tinygltf::Accessor& a, std::size_t element_size, const std::string& what) const {
    if (a.bufferView < 0) return {};  // all zeros (glTF 2.0 spec. 3.6.2.3), maybe sparse
    if (a.bufferView >= int(model.bufferViews.size())) fail(what + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= int(model.buffers.size())) fail(what + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::size_t buffer_size = model.buffers[bv.buffer].data.size();
    if (bv.byteOffset > buffer_size || bv.byteLength > buffer_size - bv.byteOffset)
      fail(what + ": bufferView " + std::to_string(a.bufferView) + " runs past the end of buffer " +
           std::to_string(bv.buffer) + " (" + std::to_string(buffer_size) + " bytes)");
    const std::size_t stride = bv.byteStride ? bv.byteStride : element_size;
    if (stride < element_size) fail(what + ": byteStride " + std::to_string(stride) + " is smaller than an element");
    const std::size_t offset = a.byteOffset;
    if (a.count > 0) {
      const std::size_t n = std::size_t(a.count);
      if (offset > bv.byteLength || (n - 1) > (bv.byteLength - offset) / stride ||
          (n - 1) * stride + element_size > bv.byteLength - offset)
        fail(what + ": accessor of " + std::to_string(a.count) + " elements runs past its bufferView (" +
             std::to_string(bv.byteLength) + " bytes)");
    }
    return {model.buffers[bv.buffer].data.data() + bv.byteOffset + offset, stride};
  }

  static std::size_t component_size(int type) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
      case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
      case TINYGLTF_COMPONENT_TYPE_INT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
      default: return 0;
    }
  }

  static std::uint32_t read_index(const unsigned char* p, int type) {
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    std::uint32_t v; std::memcpy(&v, p, 4); return v;
  }

  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || index >= int(model.accessors.size())) fail(what + ": accessor " + std::to_string(index) + " does not exist");
    return model.accessors[index];
  }

  // A VEC3 float accessor, with its sparse substitution applied (tinygltf parses but does not apply it).
  std::vector<glm::vec3> read_vec3(int index, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(what + ": accessor " + std::to_string(index) + " is not a float VEC3");
    const View v = accessor_view(a, 12, what);
    std::vector<glm::vec3> out(std::size_t(a.count), glm::vec3(0.0f));
    if (v.base)
      for (std::size_t i = 0; i < out.size(); ++i) std::memcpy(&out[i], v.base + i * v.stride, 12);
    if (a.sparse.isSparse) apply_sparse(a, out, what);
    return out;
  }

  // A float, or normalized unsigned byte or short, accessor of `min_n`..4 components (glTF 2.0
  // spec. 3.7.2.1: TEXCOORD_n and COLOR_0), as floats, 4 a vertex (missing components 1).
  std::vector<glm::vec4> read_normalized(int index, int min_n, int max_n, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    const int n = a.type == TINYGLTF_TYPE_VEC2 ? 2 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : a.type == TINYGLTF_TYPE_VEC4 ? 4 : 0;
    const int type = a.componentType;
    const bool known = type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                       (a.normalized && (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (n < min_n || n > max_n || !known)
      fail(what + ": accessor " + std::to_string(index) + " is not a float or normalized unsigned VEC" +
           std::to_string(min_n) + (max_n > min_n ? "-" + std::to_string(max_n) : ""));
    if (a.sparse.isSparse) fail(what + ": sparse accessors are supported for positions and normals only");
    const std::size_t csize = component_size(type);
    const View v = accessor_view(a, csize * std::size_t(n), what);
    std::vector<glm::vec4> out(std::size_t(a.count), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < out.size() && v.base; ++i)
      for (int k = 0; k < n; ++k) {
        const unsigned char* p = v.base + i * v.stride + std::size_t(k) * csize;
        float f;
        if (type == TINYGLTF_COMPONENT_TYPE_FLOAT) std::memcpy(&f, p, 4);
        else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) f = float(*p) / 255.0f;
        else { std::uint16_t u; std::memcpy(&u, p, 2); f = float(u) / 65535.0f; }
        if (!std::isfinite(f)) fail(what + " holds NaN or Inf");
        out[i][k] = f;
      }
    return out;
  }

  void apply_sparse(const tinygltf::Accessor& a, std::vector<glm::vec3>& out, const std::string& what) const {
    const int type = a.sparse.indices.componentType;
    const std::size_t isize = component_size(type);
    if (isize == 0 || type == TINYGLTF_COMPONENT_TYPE_FLOAT || type == TINYGLTF_COMPONENT_TYPE_BYTE ||
        type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_INT)
      fail(what + ": sparse indices have an invalid component type");
    tinygltf::Accessor ia;  // the sparse index and value arrays, checked like accessors
    ia.count = a.sparse.count;
    ia.bufferView = a.sparse.indices.bufferView;
    ia.byteOffset = non_negative(a.sparse.indices.byteOffset);
    const View iv = accessor_view(ia, isize, what + " (sparse indices)");
    tinygltf::Accessor va = ia;
    va.bufferView = a.sparse.values.bufferView;
    va.byteOffset = non_negative(a.sparse.values.byteOffset);
    const View vv = accessor_view(va, 12, what + " (sparse values)");
    if (a.sparse.count > 0 && (!iv.base || !vv.base)) fail(what + ": sparse accessor without buffer views");
    for (int i = 0; i < a.sparse.count; ++i) {
      const std::uint32_t target = read_index(iv.base + std::size_t(i) * isize, type);
      if (target >= out.size()) fail(what + ": sparse index " + std::to_string(target) + " is out of range");
      std::memcpy(&out[target], vv.base + std::size_t(i) * 12, 12);
    }
  }

  std::vector<std::uint32_t> read_indices(int index, std::size_t vertex_count, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    const int type = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR ||
        (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      fail(what + ": index accessor " + std::to_string(index) + " is not an unsigned integer SCALAR");
    if (a.sparse.isSparse) fail(what + ": sparse index accessors are not supported");
    const View v = accessor_view(a, component_size(type), what);
    std::vector<std::uint32_t> out(std::size_t(a.count), 0u);
    for (std::size_t i = 0; i < out.size() && v.base; ++i) {
      out[i] = read_index(v.base + i * v.stride, type);
      if (out[i] >= vertex_count)
        fail(what + ": index " + std::to_string(out[i]) + " is out of range (" + std::to_string(vertex_count) + " vertices)");
    }
    return out;
  }

  // Strips, fans and loops become lists (glTF 2.0 spec. 3.7.2.1), keeping the winding of a strip's
  // first triangle. GL draws a strip or loop as the segments a list of them would give (GL 4.6
  // core spec. 10.1.2-10.1.3), and llvmpipe's draw module splits it so before set-up: the list is
  // drawn as the strip is.
  static std::vector<std::uint32_t> to_list(const std::vector<std::uint32_t>& idx, int mode) {
    switch (mode) {
      case TINYGLTF_MODE_POINTS: return idx;
      case TINYGLTF_MODE_LINE: return std::vector<std::uint32_t>(idx.begin(), idx.begin() + idx.size() / 2 * 2);
      case TINYGLTF_MODE_TRIANGLES: return std::vector<std::uint32_t>(idx.begin(), idx.begin() + idx.size() / 3 * 3);
      default: break;
    }
    std::vector<std::uint32_t> out;
    if (mode == TINYGLTF_MODE_LINE_STRIP || mode == TINYGLTF_MODE_LINE_LOOP) {
      for (std::size_t i = 1; i < idx.size(); ++i) out.insert(out.end(), {idx[i - 1], idx[i]});
      if (mode == TINYGLTF_MODE_LINE_LOOP && idx.size() >= 2) out.insert(out.end(), {idx.back(), idx[0]});
      return out;
    }
    for (std::size_t i = 2; i < idx.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
        else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
      } else {
        out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
      }
    }
    return out;
  }

  static Topology topology_of(int mode) {
    if (mode == TINYGLTF_MODE_POINTS) return Topology::Points;
    if (mode <= TINYGLTF_MODE_LINE_STRIP) return Topology::Lines;  // LINES 1, LINE_LOOP 2, LINE_STRIP 3
    return Topology::Triangles;
  }

  // Without NORMAL, glTF asks for flat normals: every triangle gets its own three vertices.
  static void make_flat_normals(Mesh& m) {
    std::vector<glm::vec3> pos;
    pos.reserve(m.indices.size());
    m.normals.clear();
    // The per-vertex inputs follow their vertices into the triangles' own copies.
    auto expand = [&](auto& attribute) {
      if (attribute.empty()) return;
      std::remove_reference_t<decltype(attribute)> out;
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) out.push_back(attribute[m.indices[t + std::size_t(k)]]);
      attribute = std::move(out);
    };
    expand(m.texcoords[0]);
    expand(m.texcoords[1]);
    expand(m.colors);
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      glm::vec3 n = glm::cross(b - a, c - a);
      const float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
      pos.insert(pos.end(), {a, b, c});
      m.normals.insert(m.normals.end(), {n, n, n});
    }
    m.positions = std::move(pos);
    m.indices.resize(m.positions.size());
    for (std::size_t i = 0; i < m.indices.size(); ++i) m.indices[i] = std::uint32_t(i);
  }

  Mesh load_primitive(const tinygltf::Primitive& p, const std::string& what) const {
    Mesh m;
    auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end()) fail(what + ": primitive has no POSITION");
    m.positions = read_vec3(pos->second, what + " POSITION");
    for (const glm::vec3& v : m.positions)
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) fail(what + ": POSITION holds NaN or Inf");
    std::vector<std::uint32_t> idx;
    if (p.indices >= 0) {
      idx = read_indices(p.indices, m.positions.size(), what + " indices");
    } else {
      idx.resize(m.positions.size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = std::uint32_t(i);
    }
    m.topology = topology_of(p.mode);
    m.indices = to_list(idx, p.mode);
    m.material = p.material;
    if (p.material >= int(model.materials.size())) fail(what + ": material " + std::to_string(p.material) + " does not exist");
    auto nrm = p.attributes.find("NORMAL");
    if (nrm != p.attributes.end()) {
      m.normals = read_vec3(nrm->second, what + " NORMAL");
      if (m.normals.size() != m.positions.size()) fail(what + ": NORMAL and POSITION counts differ");
    }
    for (int set = 0; set < 2; ++set) {
      auto uv = p.attributes.find("TEXCOORD_" + std::to_string(set));
      if (uv == p.attributes.end()) continue;
      const std::string name = what + " TEXCOORD_" + std::to_string(set);
      for (const glm::vec4& t : read_normalized(uv->second, 2, 2, name)) m.texcoords[set].push_back({t.x, t.y});
      if (m.texcoords[set].size() != m.positions.size()) fail(name + " and POSITION counts differ");
    }
    auto tangent = p.attributes.find("TANGENT");
    if (tangent != p.attributes.end() && nrm != p.attributes.end()) {  // without NORMAL, TANGENT is ignored (spec. 3.7.2.1)
      m.tangents = read_normalized(tangent->second, 4, 4, what + " TANGENT");
      if (m.tangents.size() != m.positions.size()) fail(what + ": TANGENT and POSITION counts differ");
      for (const glm::vec4& t : m.tangents)
        if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z) || !std::isfinite(t.w))
          fail(what + ": TANGENT holds NaN or Inf");
    }
    auto colour = p.attributes.find("COLOR_0");
    if (colour != p.attributes.end()) {
      for (const glm::vec4& c : read_normalized(colour->second, 3, 4, what + " COLOR_0")) m.colors.push_back(glm::clamp(c, 0.0f, 1.0f));
      if (m.colors.size() != m.positions.size()) fail(what + ": COLOR_0 and POSITION counts differ");
    }
    if (nrm == p.attributes.end()) {
      if (m.topology == Topology::Triangles) {
        make_flat_normals(m);
      } else {  // nothing to light them with: drawn unlit (scene.h, Mesh::lit)
        m.normals.assign(m.positions.size(), glm::vec3(0.0f));
        m.lit = false;
      }
    }
    return m;
  }

  void load_meshes() {
    for (std::size_t mi = 0; mi < model.meshes.size(); ++mi) {
      const tinygltf::Mesh& gm = model.meshes[mi];
      meshes_of_gltf_mesh.emplace_back();
      for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
        const tinygltf::Primitive& p = gm.primitives[pi];
        const std::string what = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
        if (p.mode < TINYGLTF_MODE_POINTS || p.mode > TINYGLTF_MODE_TRIANGLE_FAN)
          fail(what + ": unknown primitive mode " + std::to_string(p.mode));
        Mesh m = load_primitive(p, what);
        m.name = gm.name.empty() ? "mesh" + std::to_string(mi) : gm.name;
        if (gm.primitives.size() > 1) m.name.append("/").append(std::to_string(pi));
        meshes_of_gltf_mesh.back().push_back(int(scene.meshes.size()));
        scene.meshes.push_back(std::move(m));
      }
    }
  }

  void load_materials() {
    for (const tinygltf::Material& gm : model.materials) {
      Material m;
      m.name = gm.name;
      const auto& pbr = gm.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() >= 3) m.base_color = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
      if (pbr.baseColorFactor.size() == 4) m.base_alpha = float(pbr.baseColorFactor[3]);
      m.metallic = float(pbr.metallicFactor);
      m.roughness = float(pbr.roughnessFactor);
      m.double_sided = gm.doubleSided;
      const std::string what = "material " + std::to_string(scene.materials.size());
      const RefRead refs[kRefs] = {texture_ref(pbr.baseColorTexture, what + ": baseColorTexture"),
                                   texture_ref(pbr.metallicRoughnessTexture, what + ": metallicRoughnessTexture"),
                                   texture_ref(gm.occlusionTexture, what + ": occlusionTexture"),
                                   texture_ref(gm.emissiveTexture, what + ": emissiveTexture"),
                                   texture_ref(gm.normalTexture, what + ": normalTexture")};
      TextureRef* into[kRefs] = {&m.base_color_texture, &m.metallic_roughness_texture, &m.occlusion_texture,
                                 &m.emissive_texture, &m.normal_texture};
      UvSlots& slots = uv_slots.emplace_back();
      assign_uv_slots(refs, slots, what);
      for (int k = 0; k < kRefs; ++k) {
        *into[k] = refs[k].ref;
        if (refs[k].ref.texture >= 0) into[k]->texcoord = slots[1] == refs[k].want ? 1 : 0;
      }
      m.occlusion_strength = float(finite(gm.occlusionTexture.strength, what + ": occlusionTexture strength"));
      if (gm.emissiveFactor.size() == 3)
        m.emissive = glm::vec3(glm::dvec3(gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]) *
                               emissive_strength(gm.extensions, what));
      m.normal_scale = float(finite(gm.normalTexture.scale, what + ": normalTexture scale"));
      if (gm.alphaMode == "MASK") {
        m.alpha_mode = Material::AlphaMode::Mask;
        m.alpha_cutoff = float(gm.alphaCutoff);
        if (!std::isfinite(m.alpha_cutoff)) fail(what + ": alphaCutoff is not a finite number");
      } else if (gm.alphaMode == "BLEND") {
        m.alpha_mode = Material::AlphaMode::Blend;
      }
      scene.materials.push_back(m);
    }
  }

  // KHR_texture_transform on a texture reference: uv' = T R S uv (its specification's matrix,
  // in double), and the texCoord set it overrides.
  struct TextureTransform {
    bool present = false;
    glm::dmat3 matrix{1.0};
    int texcoord = 0;
  };
  // The coordinates a material's textures read, at most two sets a draw: the file's set `source`,
  // transformed or not. Each texture reference names the slot it reads (TextureRef::texcoord).
  struct UvSlot {
    int source = 0;
    bool transformed = false;
    glm::dmat3 matrix{1.0};
    bool operator==(const UvSlot& o) const {
      return source == o.source && transformed == o.transformed && (!transformed || matrix == o.matrix);
    }
  };
  using UvSlots = std::array<std::optional<UvSlot>, 2>;
  std::vector<UvSlots> uv_slots;  // per material

  // A texture reference as read, and the coordinates it wants.
  struct RefRead {
    TextureRef ref;
    UvSlot want;
  };

  double finite(double x, const std::string& what) const {
    if (!std::isfinite(x)) fail(what + " is not a finite number");
    return x;
  }

  // KHR_materials_emissive_strength's factor, 1 without it.
  double emissive_strength(const tinygltf::ExtensionMap& ext, const std::string& what) const {
    auto it = ext.find("KHR_materials_emissive_strength");
    if (it == ext.end() || !it->second.Has("emissiveStrength")) return 1.0;
    const tinygltf::Value& v = it->second.Get("emissiveStrength");
    if (!v.IsNumber()) fail(what + ": emissiveStrength is not a number");
    return finite(v.GetNumberAsDouble(), what + ": emissiveStrength");
  }

  // A material's texture reference, checked, with the coordinates it reads.
  template <class Info>
  RefRead texture_ref(const Info& info, const std::string& what) const {
    if (info.index < 0) return {};
    if (info.index >= int(model.textures.size())) fail(what + " " + std::to_string(info.index) + " does not exist");
    if (info.texCoord < 0 || info.texCoord > 1)
      fail(what + " reads TEXCOORD_" + std::to_string(info.texCoord) + " (0 or 1 are drawn)");
    const TextureTransform t = texture_transform(info.extensions, info.texCoord, what);
    return {{info.index, t.texcoord}, {t.texcoord, t.present, t.matrix}};
  }

  // Each reference's slot: an untransformed set keeps its own slot, so that a material without
  // transforms reads its coordinates as the file has them; a transformed one takes its own set's
  // slot if free, else the other. A third distinct set of coordinates is read from slot 0 (a
  // warning says so).
  static constexpr int kRefs = 5;  // base colour, metallic-roughness, occlusion, emissive, normal
  void assign_uv_slots(const RefRead (&refs)[kRefs], UvSlots& slots, const std::string& what) {
    for (const RefRead& r : refs)
      if (r.ref.texture >= 0 && !r.want.transformed && !slots[std::size_t(r.want.source)]) slots[std::size_t(r.want.source)] = r.want;
    for (const RefRead& r : refs) {
      if (r.ref.texture < 0) continue;
      if (slots[0] == r.want || slots[1] == r.want) continue;
      std::optional<UvSlot>& own = slots[std::size_t(r.want.source)];
      std::optional<UvSlot>& other = slots[std::size_t(1 - r.want.source)];
      if (!own) own = r.want;
      else if (!other) other = r.want;
      else warn(what + ": its textures read more than two sets of coordinates; the others read the first");
    }
  }

  TextureTransform texture_transform(const tinygltf::ExtensionMap& ext, int texcoord, const std::string& what) const {
    TextureTransform t;
    t.texcoord = texcoord;
    auto it = ext.find("KHR_texture_transform");
    if (it == ext.end()) return t;
    const tinygltf::Value& v = it->second;
    auto number = [&](const tinygltf::Value& x) {
      if (!x.IsNumber() || !std::isfinite(x.GetNumberAsDouble())) fail(what + ": KHR_texture_transform holds a value that is not a finite number");
      return x.GetNumberAsDouble();
    };
    auto pair = [&](const char* key, glm::dvec2 fallback) {
      if (!v.Has(key)) return fallback;
      const tinygltf::Value& a = v.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2) fail(what + ": KHR_texture_transform " + key + " is not two numbers");
      return glm::dvec2(number(a.Get(0)), number(a.Get(1)));
    };
    const glm::dvec2 offset = pair("offset", {0, 0}), scale = pair("scale", {1, 1});
    const double rotation = v.Has("rotation") ? number(v.Get("rotation")) : 0.0;
    if (v.Has("texCoord")) {
      t.texcoord = int(number(v.Get("texCoord")));
      if (t.texcoord < 0 || t.texcoord > 1) fail(what + ": KHR_texture_transform texCoord " + std::to_string(t.texcoord) + " (0 or 1 are drawn)");
    }
    // Column-major, as the ratified extension writes them in GLSL: translation * rotation * scale.
    const glm::dmat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::dmat3 rotate(std::cos(rotation), std::sin(rotation), 0, -std::sin(rotation), std::cos(rotation), 0, 0, 0, 1);
    const glm::dmat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    t.present = true;
    t.matrix = translation * rotate * scaling;
    return t;
  }

  // Each mesh gets the coordinates its material's textures read, in their slots (UvSlot):
  // transformed once, in double, where a texture has a transform.
  void apply_texture_transforms() {
    for (Mesh& m : scene.meshes) {
      if (m.material < 0 || m.material >= int(uv_slots.size())) continue;
      const UvSlots& slots = uv_slots[std::size_t(m.material)];
      if ((!slots[0] || *slots[0] == UvSlot{0}) && (!slots[1] || *slots[1] == UvSlot{1})) continue;  // as read
      const std::vector<glm::vec2> file[2] = {m.texcoords[0], m.texcoords[1]};
      for (std::size_t k = 0; k < 2; ++k) {
        if (!slots[k]) continue;
        const UvSlot& slot = *slots[k];
        m.texcoords[k].clear();
        for (const glm::vec2& uv : file[slot.source])
          m.texcoords[k].push_back(slot.transformed ? glm::vec2(slot.matrix * glm::dvec3(uv.x, uv.y, 1.0)) : uv);
      }
    }
  }

  // The bytes of buffer view `index`, after checking that it fits its buffer.
  std::vector<std::uint8_t> buffer_view_bytes(int index, const std::string& what) const {
    if (index >= int(model.bufferViews.size())) fail(what + ": bufferView " + std::to_string(index) + " does not exist");
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(index)];
    if (bv.buffer < 0 || bv.buffer >= int(model.buffers.size())) fail(what + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model.buffers[std::size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      fail(what + ": bufferView " + std::to_string(index) + " runs past the end of buffer " + std::to_string(bv.buffer) + " (" +
           std::to_string(data.size()) + " bytes)");
    return {data.begin() + std::ptrdiff_t(bv.byteOffset), data.begin() + std::ptrdiff_t(bv.byteOffset + bv.byteLength)};
  }

  // Images keep their file's bytes (decoded by io/texture_files.h); textures their sampler.
  void load_textures() {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
      const tinygltf::Image& gi = model.images[i];
      TextureImage image;
      const bool data_uri = gi.uri.rfind("data:", 0) == 0;
      image.name = !gi.uri.empty() && !data_uri ? gi.uri : !gi.name.empty() ? gi.name : "image " + std::to_string(i);
      if (gi.bufferView >= 0) image.encoded = buffer_view_bytes(gi.bufferView, "image " + std::to_string(i));
      else image.encoded.assign(gi.image.begin(), gi.image.end());
      scene.images.push_back(std::move(image));
    }
    for (std::size_t i = 0; i < model.textures.size(); ++i) {
      const tinygltf::Texture& gt = model.textures[i];
      Texture t;
      t.image = gt.source;
      if (gt.source < 0 || gt.source >= int(model.images.size())) {
        warn("texture " + std::to_string(i) + " has no PNG or JPEG source (drawn white)");
        t.image = -1;
      }
      if (gt.sampler >= int(model.samplers.size())) fail("texture " + std::to_string(i) + ": sampler " + std::to_string(gt.sampler) + " does not exist");
      if (gt.sampler >= 0) t.sampler = sampler(model.samplers[std::size_t(gt.sampler)], "sampler " + std::to_string(gt.sampler));
      scene.textures.push_back(t);
    }
  }

  // glTF 2.0 spec. 5.26 (the GL enums); an absent filter is the usual trilinear (LINEAR,
  // LINEAR_MIPMAP_LINEAR), which the specification leaves to the implementation.
  Sampler sampler(const tinygltf::Sampler& gs, const std::string& what) const {
    Sampler s;
    auto wrap = [&](int v, const char* axis) {
      switch (v) {
        case 10497: return Wrap::Repeat;
        case 33071: return Wrap::ClampToEdge;
        case 33648: return Wrap::MirroredRepeat;
      }
      fail(what + ": unknown " + axis + " " + std::to_string(v));
    };
    s.wrap_s = wrap(gs.wrapS, "wrapS");
    s.wrap_t = wrap(gs.wrapT, "wrapT");
    switch (gs.magFilter) {
      case -1: case 9729: s.mag = Filter::Linear; break;
      case 9728: s.mag = Filter::Nearest; break;
      default: fail(what + ": unknown magFilter " + std::to_string(gs.magFilter));
    }
    switch (gs.minFilter) {
      case -1: case 9987: s.min = Filter::Linear, s.mip = MipFilter::Linear; break;
      case 9728: s.min = Filter::Nearest, s.mip = MipFilter::None; break;
      case 9729: s.min = Filter::Linear, s.mip = MipFilter::None; break;
      case 9984: s.min = Filter::Nearest, s.mip = MipFilter::Nearest; break;
      case 9985: s.min = Filter::Linear, s.mip = MipFilter::Nearest; break;
      case 9986: s.min = Filter::Nearest, s.mip = MipFilter::Linear; break;
      default: fail(what + ": unknown minFilter " + std::to_string(gs.minFilter));
    }
    return s;
  }

  glm::dmat4 local_matrix(const tinygltf::Node& n, int index) const {
    if (n.matrix.size() == 16) {
      glm::dmat4 m;
      for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(n.matrix[i])) fail("node " + std::to_string(index) + ": matrix holds NaN or Inf");
        glm::value_ptr(m)[i] = n.matrix[i];
      }
      return m;
    }
    glm::dmat4 m(1.0);
    auto finite = [&](const std::vector<double>& v) {
      for (double d : v) if (!std::isfinite(d)) fail("node " + std::to_string(index) + ": transform holds NaN or Inf");
    };
    finite(n.translation); finite(n.rotation); finite(n.scale);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
  }

  void add_camera(const tinygltf::Camera& gc, const glm::dmat4& world) {
    Camera c;
    c.name = gc.name;
    c.world = world;
    if (gc.type == "orthographic") {
      c.projection = Camera::Projection::Orthographic;
      c.xmag = gc.orthographic.xmag; c.ymag = gc.orthographic.ymag;
      c.znear = gc.orthographic.znear; c.zfar = gc.orthographic.zfar;
      if (!(c.zfar > c.znear) || c.xmag == 0.0 || c.ymag == 0.0) fail("orthographic camera '" + gc.name + "' has invalid extents");
    } else {
      c.yfov = gc.perspective.yfov; c.aspect = gc.perspective.aspectRatio;
      c.znear = gc.perspective.znear; c.zfar = gc.perspective.zfar;
      if (!(c.znear > 0.0) || !(c.yfov > 0.0 && c.yfov < M_PI) || (c.zfar != 0.0 && !(c.zfar > c.znear)))
        fail("perspective camera '" + gc.name + "' has invalid znear, zfar or yfov");
    }
    scene.cameras.push_back(c);
  }

  void add_light(const tinygltf::Node& n, const glm::dmat4& world) {
    auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext == n.extensions.end() || !ext->second.Has("light")) return;
    const int li = ext->second.Get("light").GetNumberAsInt();
    if (li < 0 || li >= int(model.lights.size())) fail("node '" + n.name + "': light " + std::to_string(li) + " does not exist");
    const tinygltf::Light& gl = model.lights[li];
    Light l;
    l.type = gl.type == "point" ? Light::Type::Point : gl.type == "spot" ? Light::Type::Spot : Light::Type::Directional;
    if (gl.color.size() == 3) l.color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
    l.intensity = float(gl.intensity);
    l.range = float(gl.range);
    l.inner_cone = float(gl.spot.innerConeAngle);
    l.outer_cone = float(gl.spot.outerConeAngle);
    l.position = glm::dvec3(world[3]);
    l.direction = -glm::dvec3(world[2]);  // lights shine down their local -Z
    scene.lights.push_back(l);
  }

  void visit(int index, const glm::dmat4& parent, std::vector<char>& on_path) {
    if (index < 0 || index >= int(model.nodes.size())) fail("node " + std::to_string(index) + " does not exist");
    if (on_path[index]) fail("the node graph has a cycle through node " + std::to_string(index));
    on_path[index] = 1;
    const tinygltf::Node& n = model.nodes[index];
    const glm::dmat4 world = parent * local_matrix(n, index);
    if (n.mesh >= 0) {
      if (n.mesh >= int(model.meshes.size())) fail("node " + std::to_string(index) + ": mesh " + std::to_string(n.mesh) + " does not exist");
      for (int m : meshes_of_gltf_mesh[n.mesh]) scene.instances.push_back({m, world});
    }
    if (n.camera >= 0) {
      if (n.camera >= int(model.cameras.size())) fail("node " + std::to_string(index) + ": camera " + std::to_string(n.camera) + " does not exist");
      add_camera(model.cameras[n.camera], world);
    }
    add_light(n, world);
    for (int child : n.children) visit(child, world, on_path);
    on_path[index] = 0;
  }

  void load() {
    static const std::set<std::string> supported = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                                    "KHR_texture_transform"};
    for (const std::string& e : model.extensionsRequired)
      if (!supported.count(e)) fail("required extension " + e + " is not supported");
    load_textures();
    load_materials();
    load_meshes();
    apply_texture_transforms();
    for (const Mesh& m : scene.meshes)
      if (m.material >= 0 && scene.materials[std::size_t(m.material)].normal_texture.texture >= 0 && m.tangents.empty() &&
          m.topology == Topology::Triangles)
        warn("normal textures are drawn where the mesh has TANGENT (and NORMAL); mesh '" + m.name + "' has none: drawn without its normal texture");
    std::vector<char> on_path(model.nodes.size(), 0);
    if (model.scenes.empty()) {
      warn("the file has no scene; nothing is drawn");
      return;
    }
    const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (s >= int(model.scenes.size())) fail("default scene " + std::to_string(s) + " does not exist");
    for (int root : model.scenes[s].nodes) visit(root, glm::dmat4(1.0), on_path);
  }
};

// An image's bytes are kept as they are (from a file or a data URI), for io/texture_files.h to
// decode; tinygltf's own decoder is not used. For an image in a buffer view, tinygltf 2.8 passes
// a pointer into the buffer without checking that the view fits it (the fuzzer read past a buffer
// here): those bytes are not touched, and Loader::load_textures reads the view after checking it.
bool keep_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                int size, void*) {
  if (image->bufferView < 0) image->image.assign(bytes, bytes + std::max(size, 0));
  return true;
}

// GLB header checks that tinygltf 2.7 makes too late or not at all (chunk length overflow).
void check_glb(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[20] = {};
  f.read(reinterpret_cast<char*>(h), 20);
  const std::size_t size = fs::file_size(path);
  auto u32 = [&](int o) { std::uint32_t v; std::memcpy(&v, h + o, 4); return v; };
  if (f.gcount() < 20) throw SceneError(path + ": truncated GLB header (" + std::to_string(size) + " bytes)");
  if (std::memcmp(h, "glTF", 4) != 0) throw SceneError(path + ": not a GLB file (wrong magic)");
  if (u32(4) != 2) throw SceneError(path + ": GLB version " + std::to_string(u32(4)) + " is not 2");
  if (u32(8) != size) throw SceneError(path + ": GLB length field " + std::to_string(u32(8)) + " does not match the file size " + std::to_string(size));
  if (std::uint64_t(u32(12)) + 20 > size) throw SceneError(path + ": GLB JSON chunk length " + std::to_string(u32(12)) + " runs past the end of the file");
  if (u32(16) != 0x4E4F534Au) throw SceneError(path + ": the first GLB chunk is not JSON");
}

std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

Scene load_gltf(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw SceneError(path + ": no such file");
  const std::string ext = fs::path(path).extension().string();
  const bool binary = ext == ".glb" || ext == ".GLB";
  if (binary) check_glb(path);
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(keep_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = binary ? gltf.LoadBinaryFromFile(&model, &err, &warn, path) : gltf.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {
    throw SceneError(path + ": " + one_line(e.what()));
  }
  if (!ok) throw SceneError(path + ": " + one_line(err.empty() ? "tinygltf could not parse the file" : err));
  Scene scene;
  scene.name = fs::path(path).stem().string();
  Loader loader{path, model, scene, {}, {}, {}};
  loader.load();
  return scene;
}

}  // namespace pcphong
