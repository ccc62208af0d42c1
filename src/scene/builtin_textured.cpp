// The built-in scenes of material inputs: textures, vertex colours and alpha (docs/textures.md).
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin_parts.h"

namespace pcphong::builtin {

// A checkerboard image: `checks` x `checks` squares of two colours, each square shaded a little
// across, so that neighbouring texels differ and the filtering shows.
TextureImage checkerboard(int size, int checks, glm::u8vec3 a, glm::u8vec3 b) {
  std::vector<std::uint8_t> rgba(std::size_t(size) * std::size_t(size) * 4);
  const int square = size / checks;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::u8vec3 c = ((x / square + y / square) & 1) ? b : a;
      const int shade = (x % square + y % square) * 24 / square;  // 0 .. 46
      std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4];
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::max(0, int(c[k]) - shade));
      p[3] = 255;
    }
  return mip_chain("checkerboard", size, size, std::move(rgba));
}

// A mip-mapped checkerboard floor running to the horizon, the classic of texture mapping: near the
// camera a texel covers many pixels (magnified), towards the horizon many texels fall in a pixel
// and every mip level is read; affine texture mapping bends its lines. The camera is rolled by 15
// degrees: level, every row of the floor would lie at one depth (h = 1, every model exact along
// it), rolled, its rows run from near to far.
Scene checker() {
  Scene s;
  s.name = "checker";
  Material floor = material("checkerboard", {1.0f, 1.0f, 1.0f}, 0.0f, 0.5f);
  floor.base_color_texture = {0, 0};
  s.materials = {floor};
  s.images = {checkerboard(128, 8, {230, 220, 200}, {40, 70, 150})};
  s.textures = {Texture{0, Sampler{}}};  // REPEAT, LINEAR_MIPMAP_LINEAR, LINEAR: glTF's usual
  Mesh ground = empty_mesh("ground", 0);
  add_grid(ground, {-60, 0, 8}, {120, 0, 0}, {0, 0, -1208}, 6, 40, [](const glm::dvec3&) { return glm::dvec3(0, 1, 0); });
  for (const glm::vec3& p : ground.positions) ground.texcoords[0].push_back({p.x / 4.0f, -p.z / 4.0f});
  s.meshes = {ground};
  s.instances = {{0, glm::dmat4(1.0)}};
  const double roll = 15.0 * kPi / 180.0;
  s.cameras = {look_camera({0, 2.0, 0}, {3, 0.6, -40}, 55.0, 0.1, 0.0, {std::sin(roll), std::cos(roll), 0})};
  s.lights = {sun({-0.3, -0.8, -0.5}, 1.0f), point_light({2, 3, -6}, {1.0f, 0.9f, 0.7f}, 20.0f)};
  return s;
}

// A perforated screen (glTF alphaMode MASK) before a sphere: a texture whose alpha falls from 1 to
// 0 over a few texels into round holes, so that filtered alpha crosses the cutoff inside texels,
// seen in perspective so that the holes shrink into the mip levels.
Scene alpha_mask() {
  Scene s;
  s.name = "alpha-mask";
  constexpr int kSize = 64;
  std::vector<std::uint8_t> rgba(std::size_t(kSize) * kSize * 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double dx = (x % 32) - 15.5, dy = (y % 32) - 15.5, r = std::sqrt(dx * dx + dy * dy);
      std::uint8_t* p = &rgba[(std::size_t(y) * kSize + std::size_t(x)) * 4];
      p[0] = std::uint8_t(180 + x), p[1] = std::uint8_t(120 + y), p[2] = 60;
      p[3] = std::uint8_t(std::clamp((r - 9.0) / 4.0, 0.0, 1.0) * 255.0 + 0.5);
    }
  s.images = {mip_chain("perforated", kSize, kSize, std::move(rgba))};
  s.textures = {Texture{0, Sampler{}}};
  Material screen = material("perforated", {0.9f, 0.9f, 0.9f}, 0.3f, 0.4f, true);
  screen.base_color_texture = {0, 0};
  screen.alpha_mode = Material::AlphaMode::Mask;
  screen.alpha_cutoff = 0.5f;
  s.materials = {screen, material("behind", {0.3f, 0.5f, 0.9f}, 0.0f, 0.3f)};
  Mesh panel = empty_mesh("screen", 0);
  add_grid(panel, {-3, -1.5, 0}, {6, 0, -6}, {0, 3, 0}, 4, 2, [](const glm::dvec3&) { return glm::dvec3(0.7, 0, 0.7); });
  for (const glm::vec3& p : panel.positions) panel.texcoords[0].push_back({(p.x + 3.0f) * 0.75f, (1.5f - p.y) * 0.75f});
  s.meshes = {panel, uv_sphere(40, 20, 1)};
  s.instances = {{0, glm::dmat4(1.0)}, {1, glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0, -4.5))}};
  s.cameras = {look_camera({-2.5, 0.6, 3.5}, {0.5, 0, -3}, 55.0, 0.3, 40.0)};
  s.lights = {point_light({-3, 3, 4}, {1, 1, 1}, 40.0f), sun({0.4, -0.5, -0.7}, 0.5f)};
  return s;
}

// A tunnel whose every surface reads the material textures glTF has (spec. 3.9): brick walls
// (sRGB base colour) whose roughness and metal change from brick to brick (a metallic-roughness
// texture), darkened into the corners by an occlusion texture read at the second set of
// coordinates (as a baked lightmap is), and a ceiling of lamp strips (an emissive texture, mirrored
// repeat, nearest magnification). Seen down its length, each wall's rows run from near to far.
Scene textured_corridor() {
  Scene s;
  s.name = "textured-corridor";
  s.images = {
      procedural_image("bricks", 128, 128, [](int x, int y) {
        const int row = y / 16, bx = (x + (row & 1) * 16) / 32;
        const bool mortar = y % 16 < 2 || (x + (row & 1) * 16) % 32 < 2;
        const int n = int(texel_hash(std::uint32_t(bx), std::uint32_t(row)) % 60) + int(texel_hash(std::uint32_t(x), std::uint32_t(y)) % 20);
        return mortar ? glm::u8vec4(200, 195, 185, 255) : glm::u8vec4(150 + n, 70 + n / 2, 50 + n / 3, 255);
      }),
      procedural_image("roughness-metal", 64, 64, [](int x, int y) {
        const int row = y / 8, bx = (x + (row & 1) * 8) / 16;
        const std::uint32_t h = texel_hash(std::uint32_t(bx) + 7u, std::uint32_t(row));
        const bool metal = h % 5 == 0;
        return glm::u8vec4(255, std::uint8_t(40 + h % 200), metal ? 255 : 0, 255);
      }),
      procedural_image("corners", 32, 32, [](int x, int y) {
        const double across = std::abs(x - 15.5) / 15.5, along = std::abs(y - 15.5) / 15.5;
        return glm::u8vec4(std::uint8_t(255.0 * (1.0 - 0.7 * std::pow(std::max(across, along), 3.0)) + 0.5), 0, 0, 255);
      }),
      procedural_image("lamps", 64, 16, [](int x, int y) {
        const bool lamp = x % 32 >= 6 && x % 32 < 26 && y >= 5 && y < 11;
        const int glow = lamp ? 255 : std::max(0, 60 - 12 * std::min(std::abs(y - 8), std::abs(x % 32 - 16) / 2));
        return glm::u8vec4(std::uint8_t(glow), std::uint8_t(glow * 9 / 10), std::uint8_t(glow * 7 / 10), 255);
      })};
  Sampler clamped;  // the occlusion's: across and along each surface, edge to edge, no mip levels
  clamped.wrap_s = clamped.wrap_t = Wrap::ClampToEdge, clamped.mip = MipFilter::None;
  Sampler nearest_mirrored;  // the lamps': sharp up close, filtered far off
  nearest_mirrored.wrap_s = nearest_mirrored.wrap_t = Wrap::MirroredRepeat, nearest_mirrored.mag = Filter::Nearest;
  Sampler nearest_mip;  // the metallic-roughness: LINEAR_MIPMAP_NEAREST
  nearest_mip.mip = MipFilter::Nearest;
  s.textures = {Texture{0, Sampler{}}, Texture{1, nearest_mip}, Texture{2, clamped}, Texture{3, nearest_mirrored}};
  Material wall = material("brick", {1.0f, 1.0f, 1.0f}, 1.0f, 1.0f);
  wall.base_color_texture = {0, 0};
  wall.metallic_roughness_texture = {1, 0};
  wall.occlusion_texture = {2, 1};
  wall.occlusion_strength = 0.9f;
  Material ceiling = material("lamps", {0.3f, 0.3f, 0.32f}, 0.0f, 0.6f);
  ceiling.emissive = {1.0f, 0.95f, 0.85f};
  ceiling.emissive_texture = {3, 0};
  ceiling.occlusion_texture = {2, 1};
  s.materials = {wall, ceiling};
  const double w = 2.0, h = 3.0, len = 40.0;
  Mesh walls = empty_mesh("walls", 0), top = empty_mesh("ceiling", 1);
  const auto flat = [](glm::dvec3 n) { return [=](const glm::dvec3&) { return n; }; };
  // Each surface: its texcoords 0 tile the world (a brick is 1 x 0.5 units), its texcoords 1 run
  // 0 to 1 across and along it.
  auto add_surface = [&](Mesh& m, glm::dvec3 origin, glm::dvec3 along, glm::dvec3 across, glm::dvec3 normal) {
    const std::size_t first = m.positions.size();
    add_grid(m, origin, along, across, 16, 2, flat(normal));
    for (std::size_t i = first; i < m.positions.size(); ++i) {
      const glm::dvec3 d = glm::dvec3(m.positions[i]) - origin;
      const double a = glm::dot(d, along) / glm::dot(along, along), c = glm::dot(d, across) / glm::dot(across, across);
      m.texcoords[0].push_back({float(a * glm::length(along) / 2.0), float(c * glm::length(across) / 1.5)});
      m.texcoords[1].push_back({float(c), float(a)});
    }
  };
  add_surface(walls, {-w, 0, 0}, {0, 0, -len}, {0, h, 0}, {1, 0, 0});
  add_surface(walls, {w, 0, -len}, {0, 0, len}, {0, h, 0}, {-1, 0, 0});
  add_surface(walls, {-w, 0, -len}, {0, 0, len}, {2 * w, 0, 0}, {0, 1, 0});
  add_surface(top, {-w, h, 0}, {0, 0, -len}, {2 * w, 0, 0}, {0, -1, 0});
  add_surface(walls, {-w, 0, -len}, {2 * w, 0, 0}, {0, h, 0}, {0, 0, 1});  // the far end
  s.meshes = {walls, top};
  s.instances = {{0, glm::dmat4(1.0)}, {1, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.6, 1.3, -0.5}, {-0.3, 1.5, -30.0}, 60.0, 0.1, 100.0)};
  s.lights = {point_light({0.5, 1.8, -5}, {1.0f, 0.9f, 0.8f}, 5.0f), point_light({-0.5, 1.8, -18}, {0.8f, 0.9f, 1.0f}, 20.0f),
              sun({0.2, -0.3, -1.0}, 0.2f)};
  return s;
}

// A tangent-space normal map of a height field h(x, y) over a w x h texel tile: n = normalize(
// (-dh/dx, -dh/dy, 1)) by central differences, wrapped, stored as 0.5 n + 0.5.
template <class Height>
TextureImage normal_map(const std::string& name, int width, int height, const Height& h) {
  return procedural_image(name, width, height, [&](int x, int y) {
    const double dx = h((x + 1) % width, y) - h((x + width - 1) % width, y);
    const double dy = h(x, (y + 1) % height) - h(x, (y + height - 1) % height);
    const glm::dvec3 n = glm::normalize(glm::dvec3(-dx, -dy, 2.0));
    auto byte = [](double c) { return std::uint8_t(std::lround(127.5 + 127.5 * c)); };
    return glm::u8vec4(byte(n.x), byte(n.y), byte(n.z), 255);
  });
}

// Normal textures (glTF normalTexture with TANGENT): a dimpled sphere (its tangents along the
// longitudes' direction of travel, u = i / slices) and a floor of grooved tiles to the horizon, its
// map scaled by 1.5 and mirrored, lit by a point light and a low sun that rakes the relief.
Scene normal_mapped() {
  Scene s;
  s.name = "normal-mapped";
  s.images = {normal_map("dimples", 64, 32, [](int x, int y) {
                const double u = (x % 16) - 7.5, v = (y % 16) - 7.5;
                return 6.0 * std::exp(-(u * u + v * v) / 18.0);
              }),
              normal_map("grooves", 64, 64, [](int x, int y) {
                const int gx = x % 32, gy = y % 32;
                return std::min({gx, 31 - gx, gy, 31 - gy, 4}) * 1.5 + (texel_hash(std::uint32_t(x), std::uint32_t(y)) % 3) * 0.3;
              })};
  Sampler mirrored;
  mirrored.wrap_s = mirrored.wrap_t = Wrap::MirroredRepeat;
  s.textures = {Texture{0, Sampler{}}, Texture{1, mirrored}};
  Material ball = material("dimpled", {0.8f, 0.55f, 0.3f}, 0.7f, 0.3f);
  ball.normal_texture = {0, 0};
  Material tiles = material("tiles", {0.5f, 0.55f, 0.6f}, 0.0f, 0.45f);
  tiles.normal_texture = {1, 0};
  tiles.normal_scale = 1.5f;
  s.materials = {ball, tiles};
  constexpr int kSlices = 64, kStacks = 32;
  Mesh sphere = uv_sphere(kSlices, kStacks, 0);
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    const int col = int(i % (kSlices + 1)), row = int(i / (kSlices + 1));
    const double ph = 2.0 * kPi * col / kSlices;
    sphere.texcoords[0].push_back({float(4.0 * col / kSlices), float(4.0 * row / kStacks)});  // 16 x 8 dimples
    sphere.tangents.push_back({float(-std::sin(ph)), 0.0f, float(-std::cos(ph)), 1.0f});
  }
  Mesh floor = empty_mesh("floor", 1);
  add_grid(floor, {-20, -1, 4}, {40, 0, 0}, {0, 0, -60}, 8, 12, [](const glm::dvec3&) { return glm::dvec3(0, 1, 0); });
  for (const glm::vec3& p : floor.positions) {
    floor.texcoords[0].push_back({(p.x + 20.0f) / 2.0f, (4.0f - p.z) / 2.0f});
    floor.tangents.push_back({1.0f, 0.0f, 0.0f, -1.0f});  // +u along x; +v along -z, so the bitangent is -cross(n, t)
  }
  s.meshes = {sphere, floor};
  s.instances = {{0, glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.2, -3.5)), 0.4, glm::dvec3(0.2, 1, 0))},
                 {1, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.4, 0.9, 0.6}, {0, -0.2, -6}, 55.0, 0.2, 100.0)};
  s.lights = {point_light({-1.5, 2.0, -1.5}, {1.0f, 0.95f, 0.9f}, 12.0f), sun({0.8, -0.25, -0.5}, 0.8f)};
  return s;
}

// Two panes of tinted glass (glTF alphaMode BLEND) before a sphere, drawn back to front after it:
// the farther pane's alpha comes from its texture (a gradient with stripes), the nearer one's from
// its vertex colours times its factor, and where they overlap the sphere shows through both.
Scene alpha_blend() {
  Scene s;
  s.name = "alpha-blend";
  s.images = {procedural_image("tinted", 64, 64, [](int x, int y) {
    const int alpha = 40 + 3 * y + ((x / 8) % 2) * 30;  // 40 .. 259, clamped below
    return glm::u8vec4(std::uint8_t(90 + x), std::uint8_t(160 + y), 230, std::uint8_t(std::min(alpha, 245)));
  })};
  s.textures = {Texture{0, Sampler{}}};
  Material far_pane = material("tinted glass", {1.0f, 1.0f, 1.0f}, 0.0f, 0.2f, true);
  far_pane.base_color_texture = {0, 0};
  far_pane.alpha_mode = Material::AlphaMode::Blend;
  Material near_pane = material("smoked glass", {0.9f, 0.6f, 0.4f}, 0.0f, 0.3f, true);
  near_pane.base_alpha = 0.8f;
  near_pane.alpha_mode = Material::AlphaMode::Blend;
  s.materials = {material("behind", {0.3f, 0.8f, 0.4f}, 0.2f, 0.35f), far_pane, near_pane};
  Mesh far = empty_mesh("far pane", 1), near = empty_mesh("near pane", 2);
  add_grid(far, {-2.0, -1.4, -2.6}, {3.2, 0, -0.8}, {0, 2.6, 0}, 4, 2, [](const glm::dvec3&) { return glm::dvec3(0.24, 0, 0.97); });
  for (const glm::vec3& p : far.positions) far.texcoords[0].push_back({(p.x + 2.0f) / 1.6f, (1.2f - p.y) / 1.3f});
  add_grid(near, {-0.6, -1.0, -1.2}, {2.2, 0, 0.4}, {0, 2.0, 0}, 3, 3, [](const glm::dvec3&) { return glm::dvec3(-0.18, 0, 0.98); });
  for (const glm::vec3& p : near.positions)
    near.colors.push_back({1.0f, 0.8f + 0.2f * p.y, 1.0f, std::clamp(0.25f + 0.3f * (p.x + 0.6f), 0.0f, 1.0f)});
  s.meshes = {uv_sphere(40, 20, 0), far, near};
  s.instances = {{0, glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, 0, -4.2))}, {1, glm::dmat4(1.0)}, {2, glm::dmat4(1.0)}};
  s.cameras = {look_camera({0.3, 0.6, 2.5}, {0, 0, -3}, 50.0, 0.3, 30.0)};
  s.lights = {point_light({-2, 3, 3}, {1, 1, 1}, 30.0f), sun({0.4, -0.5, -0.7}, 0.5f)};
  return s;
}

// Spheres whose colour comes from their vertices (glTF COLOR_0), untextured: the colour is
// interpolated across each triangle like the normal and multiplies the material's base colour.
Scene vertex_colours() {
  Scene s;
  s.name = "vertex-colours";
  s.materials = {material("painted", {1.0f, 1.0f, 1.0f}, 0.1f, 0.4f), material("tinted", {0.9f, 0.8f, 0.6f}, 0.6f, 0.3f)};
  for (int m = 0; m < 2; ++m) {
    Mesh sphere = uv_sphere(48, 24, m);
    for (const glm::vec3& p : sphere.positions)
      sphere.colors.push_back(m == 0 ? glm::vec4(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f - 0.5f * p.z, 1.0f)
                                     : glm::vec4(0.5f + 0.5f * std::sin(6.0f * p.y), 0.3f, 0.5f + 0.5f * std::cos(5.0f * p.x), 1.0f));
    s.meshes.push_back(sphere);
  }
  s.instances = {{0, glm::translate(glm::dmat4(1.0), glm::dvec3(-1.2, 0, 0))},
                 {1, glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0, -1.5))}};
  s.cameras = {look_camera({0, 1.0, 4.5}, {0, 0, -0.5}, 50.0, 0.5, 30.0)};
  s.lights = {point_light({-3, 4, 4}, {1, 1, 1}, 50.0f), sun({0.5, -0.4, -0.7}, 0.4f)};
  return s;
}

}  // namespace pcphong::builtin
