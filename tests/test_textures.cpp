// Material inputs: llvmpipe's sRGB decode table, the mip chain, and the loader's textures,
// coordinates and colours, with the one-line errors of bad images and samplers. (That both
// renderers sample alike is the identity gates' part: identical.textured.*, identical.khronos.*.)
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/lighting.h"
#include "cpu/cpu_renderer.h"
#include "cpu/texture_sample.h"
#include "io/image_io.h"
#include "io/texture_files.h"
#include "scene/gltf_io.h"
#include "scene/builtin_scenes.h"
#include "scene/mipmap.h"
#include "temp_dir.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kGuides = fs::path(PCPHONG_SHARED_SCENES) / ".." / "guides";

TEST(Textures, TheSrgbDecodeIsLlvmpipesPolynomial) {
  const float* lut = srgb_decode_table();
  // MESA-TEXTURES.md, section 5: these three and 0 are quoted there.
  EXPECT_EQ(std::bit_cast<std::uint32_t>(lut[0]), 0u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(lut[1]), 0x39a32d56u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(lut[128]), 0x3E5DD65Cu);
  EXPECT_EQ(lut[255], 1.0f);
  const fs::path table = kGuides / "MESA-SRGB-DECODE.txt";
  if (!fs::exists(table)) GTEST_SKIP() << "SKIPPED: " << table << " is absent; checked the quoted values only";
  std::ifstream in(table);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int v = 0;
    std::string bits;
    fields >> v >> bits;
    ASSERT_GE(v, 0);
    ASSERT_LT(v, 256);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(lut[v]), std::uint32_t(std::stoul(bits, nullptr, 16))) << "value " << v;
    ++rows;
  }
  EXPECT_EQ(rows, 256);
}

TEST(Textures, TheMipChainHalvesWithLlvmpipesRoundedAverages) {
  // 3x2: level 1 is 1x1 from the box (0,0)-(1,1), the odd column dropped; level 0 kept as given.
  std::vector<std::uint8_t> rgba = {10, 0, 0, 255, 21, 0, 0, 255, 200, 0, 0, 255,  // top row
                                    30, 0, 0, 255, 44, 0, 0, 255, 200, 0, 0, 255};
  const TextureImage image = mip_chain("test", 3, 2, rgba);
  ASSERT_EQ(image.levels.size(), 2u);
  EXPECT_EQ(image.levels[0].rgba, rgba);
  EXPECT_EQ(image.levels[1].width, 1);
  EXPECT_EQ(image.levels[1].height, 1);
  // avg(avg(10, 21), avg(30, 44)) = avg(16, 37) = 27, avg(a, b) = (a + b + 1) >> 1.
  EXPECT_EQ(image.levels[1].rgba[0], 27);
  EXPECT_EQ(image.levels[1].rgba[3], 255);
  EXPECT_EQ(mip_chain("square", 8, 8, std::vector<std::uint8_t>(256, 7)).levels.size(), 4u);  // 8, 4, 2, 1
  EXPECT_THROW(mip_chain("short", 2, 2, std::vector<std::uint8_t>(15)), std::invalid_argument);
}

// A NaN or huge coordinate reads inside the texture (ASan's build checks each read); the 8-bit
// path's integer weights keep the result finite.
TEST(Textures, NanCoordinatesReadInsideTheTexture) {
  const TextureImage image = mip_chain("test", 3, 5, std::vector<std::uint8_t>(60, 9));
  const TextureView view = texture_view(image);
  for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat})
    for (bool srgb : {false, true}) {
      Sampler s;
      s.wrap_s = s.wrap_t = wrap;
      const float nan = std::nanf("");
      const QuadLod lod = quad_lod(view, s, QuadCoords{{nan, nan, nan}, {nan, nan, nan}});
      const glm::vec4 c = sample_texture(view, s, srgb, nan, 1e30f, lod, lod);
      if (!srgb && wrap != Wrap::MirroredRepeat) {
        EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.a));
      }
    }
}

// ---- The loader.

// A quad with TEXCOORD_0 as normalized bytes, COLOR_0 as normalized shorts (VEC3), a material
// reading image.png through a sampler and a texture transform.
json textured_quad(std::vector<unsigned char>& bin) {
  const float pos[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::uint8_t uv[8] = {0, 0, 255, 0, 255, 255, 0, 255};
  const std::uint16_t colour[12] = {65535, 0, 0, 0, 65535, 0, 0, 0, 65535, 65535, 65535, 65535};
  const std::uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
  bin.clear();
  json views = json::array();
  auto view = [&](const void* p, std::size_t n) {
    while (bin.size() % 4) bin.push_back(0);
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", n}});
    bin.insert(bin.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + n);
    return int(views.size()) - 1;
  };
  json accessors = json::array();
  accessors.push_back({{"bufferView", view(pos, sizeof pos)}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  accessors.push_back({{"bufferView", view(uv, sizeof uv)}, {"componentType", 5121}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}});
  accessors.push_back({{"bufferView", view(colour, sizeof colour)}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC3"}});
  accessors.push_back({{"bufferView", view(idx, sizeof idx)}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}});
  json j;
  j["asset"] = {{"version", "2.0"}};
  j["bufferViews"] = views;
  j["accessors"] = accessors;
  j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}, {"COLOR_0", 2}}}, {"indices", 3}, {"material", 0}}}}}};
  json texture_info = {{"index", 0}};
  texture_info["extensions"]["KHR_texture_transform"]["offset"] = {0.5, 0.25};
  json material;
  material["pbrMetallicRoughness"]["baseColorTexture"] = texture_info;
  material["alphaMode"] = "MASK";
  material["alphaCutoff"] = 0.25;
  j["materials"] = json::array({material});
  j["textures"] = {{{"source", 0}, {"sampler", 0}}};
  j["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9985}}};
  j["images"] = {{{"uri", "image.png"}}};
  j["nodes"] = {{{"mesh", 0}}};
  j["scenes"] = {{{"nodes", {0}}}};
  j["scene"] = 0;
  return j;
}

std::string write_doc(const fs::path& dir, json j, const std::vector<unsigned char>& bin) {
  j["buffers"] = {{{"uri", "quad.bin"}, {"byteLength", bin.size()}}};
  std::ofstream(dir / "quad.bin", std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
  std::ofstream(dir / "quad.gltf") << j.dump();
  return (dir / "quad.gltf").string();
}

Scene load_with_images(const std::string& path) {
  Scene s = load_gltf(path);
  decode_scene_images(s, path);
  return s;
}

TEST(Textures, TheLoaderReadsTexturesCoordinatesColoursAndSamplers) {
  TempDir t;
  std::vector<unsigned char> bin;
  const json j = textured_quad(bin);
  std::vector<std::uint8_t> png(4 * 2 * 4);
  for (std::size_t i = 0; i < png.size(); ++i) png[i] = std::uint8_t(i * 7);
  write_rgba8((t.path / "image.png").string(), 4, 2, png);
  const Scene s = load_with_images(write_doc(t.path, j, bin));
  ASSERT_EQ(s.images.size(), 1u);
  EXPECT_EQ(s.images[0].name, "image.png");
  ASSERT_EQ(s.images[0].levels.size(), 3u);  // 4x2, 2x1, 1x1
  EXPECT_EQ(s.images[0].levels[0].rgba, png);
  EXPECT_TRUE(s.images[0].encoded.empty());
  ASSERT_EQ(s.textures.size(), 1u);
  const Sampler& smp = s.textures[0].sampler;
  EXPECT_EQ(smp.wrap_s, Wrap::ClampToEdge);
  EXPECT_EQ(smp.wrap_t, Wrap::MirroredRepeat);
  EXPECT_EQ(smp.mag, Filter::Nearest);
  EXPECT_EQ(smp.min, Filter::Linear);
  EXPECT_EQ(smp.mip, MipFilter::Nearest);
  ASSERT_EQ(s.materials[0].base_color_texture.texture, 0);
  EXPECT_EQ(s.materials[0].alpha_mode, Material::AlphaMode::Mask);
  EXPECT_EQ(s.materials[0].alpha_cutoff, 0.25f);
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.texcoords[0].size(), 6u);  // no NORMAL: flat, a vertex per corner of (0 1 2) (0 2 3)
  // uv (1, 1) from bytes 255, then the transform's offset (0.5, 0.25).
  EXPECT_FLOAT_EQ(m.texcoords[0][2].x, 1.5f);
  EXPECT_FLOAT_EQ(m.texcoords[0][2].y, 1.25f);
  ASSERT_EQ(m.colors.size(), 6u);
  EXPECT_EQ(m.colors[1], glm::vec4(0, 1, 0, 1));  // VEC3 gets alpha 1
}

// The other three textures, emissive strength and occlusion strength, and the coordinates each
// reads: a transformed set takes a slot of its own beside the untransformed one; a third distinct
// set reads slot 0, with a warning.
TEST(Textures, TheLoaderReadsTheMaterialMapsEachAtItsCoordinates) {
  TempDir t;
  std::vector<unsigned char> bin;
  json j = textured_quad(bin);
  write_rgba8((t.path / "image.png").string(), 1, 1, {255, 255, 255, 255});
  json& material = j["materials"][0];
  material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};  // set 0, as read
  material["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
  material["occlusionTexture"] = {{"index", 0}, {"strength", 0.75}};
  json emissive = {{"index", 0}};
  emissive["extensions"]["KHR_texture_transform"]["scale"] = {2.0, 2.0};
  material["emissiveTexture"] = emissive;  // set 0, transformed: slot 1
  material["emissiveFactor"] = {1.0, 0.5, 0.25};
  material["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 4.0;
  Scene s = load_with_images(write_doc(t.path, j, bin));
  const Material& m = s.materials[0];
  EXPECT_EQ(m.metallic_roughness_texture.texture, 0);
  EXPECT_EQ(m.occlusion_texture.texture, 0);
  EXPECT_EQ(m.occlusion_strength, 0.75f);
  EXPECT_EQ(m.emissive, glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_EQ(m.base_color_texture.texcoord, 0);
  EXPECT_EQ(m.emissive_texture.texcoord, 1);
  const Mesh& mesh = s.meshes[0];
  ASSERT_EQ(mesh.texcoords[1].size(), mesh.texcoords[0].size());
  EXPECT_FLOAT_EQ(mesh.texcoords[0][2].x, 1.0f);  // uv (1, 1) as read
  EXPECT_FLOAT_EQ(mesh.texcoords[1][2].x, 2.0f);  // and scaled
  EXPECT_TRUE(s.warnings.empty());
  // A third: occlusion's with an offset takes slot 1 first (references are read in the
  // specification's order), and emissive's falls back to slot 0.
  material["occlusionTexture"]["extensions"]["KHR_texture_transform"]["offset"] = {0.5, 0.0};
  s = load_with_images(write_doc(t.path, j, bin));
  EXPECT_EQ(s.materials[0].occlusion_texture.texcoord, 1);
  EXPECT_EQ(s.materials[0].emissive_texture.texcoord, 0);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("more than two sets of coordinates"), std::string::npos) << s.warnings[0];
}

// Appends a float accessor of `count` VECn to the document built by textured_quad.
int add_floats(json& j, std::vector<unsigned char>& bin, const std::vector<float>& values, int n) {
  while (bin.size() % 4) bin.push_back(0);
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", values.size() * 4}});
  const auto* p = reinterpret_cast<const unsigned char*>(values.data());
  bin.insert(bin.end(), p, p + values.size() * 4);
  j["accessors"].push_back({{"bufferView", int(j["bufferViews"].size()) - 1}, {"componentType", 5126},
                            {"count", int(values.size()) / n}, {"type", "VEC" + std::to_string(n)}});
  return int(j["accessors"].size()) - 1;
}

TEST(Textures, ANormalTextureIsReadWithItsScaleWhereTheMeshHasTangents) {
  TempDir t;
  std::vector<unsigned char> bin;
  json j = textured_quad(bin);
  write_rgba8((t.path / "image.png").string(), 1, 1, {128, 128, 255, 255});
  j["materials"][0]["normalTexture"] = {{"index", 0}, {"scale", 0.5}};
  json& attributes = j["meshes"][0]["primitives"][0]["attributes"];
  attributes["NORMAL"] = add_floats(j, bin, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, 3);
  attributes["TANGENT"] = add_floats(j, bin, {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1}, 4);
  Scene s = load_with_images(write_doc(t.path, j, bin));
  EXPECT_EQ(s.materials[0].normal_texture.texture, 0);
  EXPECT_EQ(s.materials[0].normal_scale, 0.5f);
  ASSERT_EQ(s.meshes[0].tangents.size(), 4u);
  EXPECT_EQ(s.meshes[0].tangents[2], glm::vec4(1, 0, 0, -1));
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_TRUE(mesh_material_inputs(s, s.meshes[0]).textures[kNormal].image);
  // Without TANGENT: one warning, and the normal texture is not read.
  attributes.erase("TANGENT");
  s = load_with_images(write_doc(t.path, j, bin));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("has none: drawn without its normal texture"), std::string::npos) << s.warnings[0];
  EXPECT_FALSE(mesh_material_inputs(s, s.meshes[0]).textures[kNormal].image);
  // Without NORMAL, TANGENT is ignored (glTF 2.0 spec. 3.7.2.1): the mesh is flat-shaded.
  attributes.erase("NORMAL");
  attributes["TANGENT"] = add_floats(j, bin, {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, 4);
  s = load_with_images(write_doc(t.path, j, bin));
  EXPECT_TRUE(s.meshes[0].tangents.empty());
}

TEST(Textures, AKhronosJpegDecodes) {
  const fs::path vc = fs::path(PCPHONG_SHARED_SCENES) / "khronos" / "VC" / "VC.gltf";
  if (!fs::exists(vc)) GTEST_SKIP() << "SKIPPED: " << vc << " is absent (its images are the JPEGs this reads)";
  const Scene s = load_with_images(vc.string());
  std::size_t jpegs = 0;
  for (const TextureImage& image : s.images) {
    ASSERT_FALSE(image.levels.empty()) << image.name;
    jpegs += image.name.find(".jp") != std::string::npos;
  }
  EXPECT_GT(jpegs, 0u);
}

// Each bad image or sampler: SceneError, one line, naming the scene file and the cause.
void expect_bad(const std::function<void(json&, const fs::path&)>& spoil, const std::string& cause) {
  TempDir t;
  std::vector<unsigned char> bin;
  json j = textured_quad(bin);
  write_rgba8((t.path / "image.png").string(), 2, 2, std::vector<std::uint8_t>(16, 100));
  spoil(j, t.path);
  const std::string path = write_doc(t.path, j, bin);
  try {
    load_with_images(path);
    FAIL() << "loaded: " << cause;
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(cause), std::string::npos) << m;
  }
}

TEST(Textures, BadImagesAndSamplersAreOneLineNamingTheFileAndTheCause) {
  expect_bad([](json& j, const fs::path&) { j["images"][0]["uri"] = "missing.png"; }, "missing.png");
  expect_bad([](json&, const fs::path& d) { std::ofstream(d / "image.png", std::ios::trunc); }, "empty");
  expect_bad([](json&, const fs::path& d) { std::ofstream(d / "image.png", std::ios::trunc) << "GIF89a not a png"; },
             "not a PNG or JPEG file");
  expect_bad([](json&, const fs::path& d) {
    std::ofstream f(d / "image.png", std::ios::trunc | std::ios::binary);
    f << "\x89PNG\r\n\x1a\n" << std::string(40, '\x07');
  }, "image 0 ('image.png')");
  expect_bad([](json&, const fs::path& d) {
    write_rgba8((d / "image.png").string(), kMaxTextureSide + 1, 1, std::vector<std::uint8_t>(std::size_t(kMaxTextureSide + 1) * 4, 0));
  }, "is too large");
  expect_bad([](json& j, const fs::path&) { j["samplers"][0]["wrapS"] = 1234; }, "sampler 0: unknown wrapS 1234");
  expect_bad([](json& j, const fs::path&) { j["samplers"][0]["minFilter"] = 9999; }, "unknown minFilter 9999");
  expect_bad([](json& j, const fs::path&) { j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 5; },
             "baseColorTexture 5 does not exist");
  expect_bad([](json& j, const fs::path&) { j["materials"][0]["occlusionTexture"] = {{"index", 3}}; },
             "occlusionTexture 3 does not exist");
  expect_bad([](json& j, const fs::path&) { j["materials"][0]["normalTexture"] = {{"index", 7}}; },
             "material 0: normalTexture 7 does not exist");
  expect_bad([](json& j, const fs::path&) { j["materials"][0]["emissiveTexture"] = {{"index", 0}, {"texCoord", 2}}; },
             "emissiveTexture reads TEXCOORD_2");
  expect_bad([](json& j, const fs::path&) {
    j["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = "bright";
  }, "emissiveStrength is not a number");
}

// ---- The draw.

// A span model leaves the colour of a draw whose vertex colours are all white uninterpolated
// (UsedVaryings::colour: it is 1 at every pixel); its pixels are those of the same draw whose
// colour is interpolated, here because one vertex that no triangle draws is not white.
TEST(Textures, AllWhiteVertexColoursDrawAsTheirInterpolatedValues) {
  const auto cpu = make_cpu_renderer();
  for (const char* name : {"checker", "normal-mapped", "alpha-mask", "alpha-blend"}) {
    const Scene plain = find_builtin_scene(name)->make();
    Scene coloured = plain;
    int changed = 0;
    for (Mesh& m : coloured.meshes) {
      if (!uses_material_inputs(coloured, m) || !m.colors.empty() || m.positions.empty()) continue;
      m.colors.assign(m.positions.size(), glm::vec4(1.0f));
      m.positions.push_back(m.positions[0]), m.normals.push_back(m.normals[0]), m.colors.push_back(glm::vec4(0.5f));
      for (std::vector<glm::vec2>& uv : m.texcoords)
        if (!uv.empty()) uv.push_back(uv[0]);
      if (!m.tangents.empty()) m.tangents.push_back(m.tangents[0]);
      ++changed;
    }
    ASSERT_GT(changed, 0) << name;
    for (const char* model : {"exact", "cubic", "rate:4", "plane"}) {
      RenderOptions o;
      o.model = model, o.colour8 = true, o.threads = 1;
      const View view = make_view(plain, 0, {320, 240});
      const Image a = cpu->render(plain, view, o), b = cpu->render(coloured, view, o);
      ASSERT_EQ(a.rgba8.size(), b.rgba8.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < a.pixel_count(); ++i) differ += !(a.rgba8[i] == b.rgba8[i]) || a.depth[i] != b.depth[i];
      EXPECT_EQ(differ, 0u) << name << " " << model;
    }
  }
}

}  // namespace
}  // namespace pcphong
