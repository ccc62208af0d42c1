// Built-in scenes: each exports as glTF that the loader reads back identically.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/texture_files.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_io.h"

namespace pcphong {
namespace {

namespace fs = std::filesystem;

TEST(Builtin, AtLeastTheSixPerspectiveScenes) {
  for (const char* name : {"corridor", "horizon", "spheres", "grazing", "nearplane", "tiny"})
    EXPECT_NE(find_builtin_scene(name), nullptr) << name;
}

TEST(Builtin, GlbExportReadsBackIdentically) {
  const fs::path dir = fs::temp_directory_path() / ("pcphong_builtin_glb_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const BuiltinScene& b : builtin_scenes()) {
    const Scene a = b.make();
    const std::string path = (dir / (b.name + ".glb")).string();
    save_glb(a, path, png_of);
    Scene r = load_gltf(path);
    decode_scene_images(r, path);
    ASSERT_EQ(a.meshes.size(), r.meshes.size()) << b.name;
    for (std::size_t i = 0; i < a.meshes.size(); ++i) EXPECT_EQ(a.meshes[i].positions, r.meshes[i].positions) << b.name;
    EXPECT_EQ(a.lights.size(), r.lights.size());
  }
  fs::remove_all(dir);
}

TEST(Builtin, ExportReadsBackIdentically) {
  const fs::path dir = fs::temp_directory_path() / ("pcphong_builtin_export_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const BuiltinScene& b : builtin_scenes()) {
    const Scene a = b.make();
    const std::string path = (dir / (b.name + ".gltf")).string();
    save_gltf(a, path, png_of);
    Scene r = load_gltf(path);
    decode_scene_images(r, path);
    ASSERT_EQ(a.meshes.size(), r.meshes.size()) << b.name;
    for (std::size_t i = 0; i < a.meshes.size(); ++i) {
      EXPECT_EQ(a.meshes[i].positions, r.meshes[i].positions) << b.name;
      EXPECT_EQ(a.meshes[i].normals, r.meshes[i].normals) << b.name;
      EXPECT_EQ(a.meshes[i].indices, r.meshes[i].indices) << b.name;
      EXPECT_EQ(a.meshes[i].material, r.meshes[i].material) << b.name;
      EXPECT_EQ(a.meshes[i].texcoords[0], r.meshes[i].texcoords[0]) << b.name;
      EXPECT_EQ(a.meshes[i].texcoords[1], r.meshes[i].texcoords[1]) << b.name;
      EXPECT_EQ(a.meshes[i].colors, r.meshes[i].colors) << b.name;
    }
    // Images as PNG, their mip chains built again by the same rule; textures with their samplers.
    ASSERT_EQ(a.images.size(), r.images.size()) << b.name;
    for (std::size_t i = 0; i < a.images.size(); ++i) {
      ASSERT_EQ(a.images[i].levels.size(), r.images[i].levels.size()) << b.name;
      for (std::size_t l = 0; l < a.images[i].levels.size(); ++l)
        EXPECT_EQ(a.images[i].levels[l].rgba, r.images[i].levels[l].rgba) << b.name << " level " << l;
    }
    ASSERT_EQ(a.textures.size(), r.textures.size()) << b.name;
    for (std::size_t i = 0; i < a.textures.size(); ++i) {
      EXPECT_EQ(a.textures[i].image, r.textures[i].image) << b.name;
      const Sampler &x = a.textures[i].sampler, &y = r.textures[i].sampler;
      EXPECT_TRUE(x.wrap_s == y.wrap_s && x.wrap_t == y.wrap_t && x.mag == y.mag && x.min == y.min && x.mip == y.mip) << b.name;
    }
    ASSERT_EQ(a.instances.size(), r.instances.size());
    for (std::size_t i = 0; i < a.instances.size(); ++i) {
      EXPECT_EQ(a.instances[i].mesh, r.instances[i].mesh);
      EXPECT_EQ(a.instances[i].world, r.instances[i].world);
    }
    ASSERT_EQ(a.materials.size(), r.materials.size());
    for (std::size_t i = 0; i < a.materials.size(); ++i) {
      EXPECT_EQ(a.materials[i].base_color, r.materials[i].base_color);
      EXPECT_EQ(a.materials[i].metallic, r.materials[i].metallic);
      EXPECT_EQ(a.materials[i].roughness, r.materials[i].roughness);
      EXPECT_EQ(a.materials[i].double_sided, r.materials[i].double_sided);
      EXPECT_EQ(a.materials[i].base_alpha, r.materials[i].base_alpha);
      EXPECT_EQ(a.materials[i].base_color_texture.texture, r.materials[i].base_color_texture.texture);
      EXPECT_EQ(a.materials[i].base_color_texture.texcoord, r.materials[i].base_color_texture.texcoord);
    }
    ASSERT_EQ(a.cameras.size(), r.cameras.size());
    for (std::size_t i = 0; i < a.cameras.size(); ++i) {
      EXPECT_EQ(a.cameras[i].world, r.cameras[i].world);
      EXPECT_EQ(a.cameras[i].yfov, r.cameras[i].yfov);
      EXPECT_EQ(a.cameras[i].znear, r.cameras[i].znear);
      EXPECT_EQ(a.cameras[i].zfar, r.cameras[i].zfar);
    }
    ASSERT_EQ(a.lights.size(), r.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
      EXPECT_EQ(a.lights[i].type, r.lights[i].type);
      EXPECT_EQ(a.lights[i].position, r.lights[i].position);
      EXPECT_EQ(a.lights[i].direction, r.lights[i].direction);
      EXPECT_EQ(a.lights[i].intensity, r.lights[i].intensity);
      EXPECT_EQ(a.lights[i].color, r.lights[i].color);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pcphong
