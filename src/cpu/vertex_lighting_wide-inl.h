// Stage 1's lighting for `gouraud` (vertex_lighting.cpp, light_vertices) a vector of vertices at a
// time: each face's colour, or light sums, by Light (Normalize and Phong, the facing a negation
// after the normalizing, as -shader_normalize(n) is), the scalar code's steps bit for bit.
// A textual part of shade_wide.cpp, included inside its Highway target namespace once for each
// target (foreach_target), so it has no include guard and includes nothing itself. It uses its
// types and helpers (D, V3, Light, kLitTogether). tests/test_wide.cpp holds it to the scalar code.
// NOLINT(build/header_guard)

// The block's vertices from `at` on, kLitTogether vectors, lit once for each face and material
// into out[face * materials + q].
template <bool kOrtho>
HWY_NOINLINE void LightVertexVectors(ShadeContext& ctx, const PhongMaterial* const* materials, int material_count,
                                     int faces, VertexLightBlock& b, std::size_t at) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  for (int face = 0; face < faces; ++face)
    for (int q = 0; q < material_count; ++q) {
      V3 n[kLitTogether], p[kLitTogether], c[kLitTogether];
      for (int k = 0; k < kLitTogether; ++k) {
        const std::size_t i = at + std::size_t(k) * lanes;
        n[k] = {hn::LoadU(d, b.normal[0] + i), hn::LoadU(d, b.normal[1] + i), hn::LoadU(d, b.normal[2] + i)};
        p[k] = {hn::LoadU(d, b.position[0] + i), hn::LoadU(d, b.position[1] + i), hn::LoadU(d, b.position[2] + i)};
      }
      ctx.flip_normal = face == 1, ctx.material = materials[q];
      Light<kOrtho, kLitTogether>(ctx, n, p, c);
      float(&out)[3][VertexLightBlock::kVertices] = b.out[face * material_count + q];
      for (int k = 0; k < kLitTogether; ++k) {
        const std::size_t i = at + std::size_t(k) * lanes;
        hn::StoreU(c[k].x, d, out[0] + i), hn::StoreU(c[k].y, d, out[1] + i), hn::StoreU(c[k].z, d, out[2] + i);
      }
    }
}

// WideVertexLighting (shade_wide.h). The block's arrays are whole multiples of kLitTogether
// vectors: lanes past its count are lit too, from whatever they hold, and not read.
void LightVertexBlock(const std::vector<EyeLight>& lights, bool orthographic, const PhongMaterial* const* materials,
                      int material_count, bool double_sided, VertexLightBlock& b) {
  static_assert(VertexLightBlock::kVertices % (kLitTogether * kMaxLanes) == 0);
  ShadeContext ctx{};
  ctx.lights = &lights;
  const std::size_t step = kLitTogether * hn::Lanes(D());
  for (std::size_t at = 0; at < std::size_t(b.count); at += step)
    orthographic ? LightVertexVectors<true>(ctx, materials, material_count, double_sided ? 2 : 1, b, at)
                 : LightVertexVectors<false>(ctx, materials, material_count, double_sided ? 2 : 1, b, at);
}
