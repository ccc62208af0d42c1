// A textured span's deferred pixels (shade_inputs.cpp, MaterialReads), a vector at a time: their
// depth test, their varyings from t_w, their coefficients and unit normals from their texels, and
// their lighting (LightMaterialPixels), each step the scalar step (a + w (b - a); phong_at's
// products and sums in its order; shader_normalize; std::clamp with its comparisons). tests/test_wide.cpp holds them to the scalar code bit for bit.
// A textual part of shade_wide.cpp, which includes it inside its Highway target namespace once for
// each target (foreach_target), so it has no include guard and includes nothing itself:
// shade_wide.cpp stays the one file that includes Highway. It uses its types and helpers (D, DI,
// V, V3, Normalize, StdClamp, TestDepth, Append, Phong, LaneMaterials, PackRgba8, BlendPackRgba8).
// NOLINT(build/header_guard)

// WideMaterialDepthTest (shade_wide.h): depth_row's depths and shade_pixels' test (TestDepth), the
// passing pixels appended (Append) with their frame indices and indices in the span. A loop of
// scalar compares and stores had been a fifth of stage_deferred's samples (perf, MultiUVTest).
void MaterialDepthTest(const SetupTriangle& t, Image& frame, int x0, int count, int y, bool write_depth, MaterialReads& reads) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const std::size_t row = frame.index(0, y);
  const V yv = hn::Set(d, float(y));
  int n = reads.count;
  for (int i = 0; i < count; i += lanes) {
    const PixelVector px = TestDepth(t, frame, row, x0, i, count, yv);
    const std::uint64_t bits = MaskBits(px.pass);
    if (bits == 0) continue;
    if (write_depth) hn::BlendedStore(px.z, px.pass, d, &frame.depth[px.at]);
    const auto pass = hn::RebindMask(di, px.pass);
    Append(d, px.z, px.pass, bits, reads.depth.data() + n);
    Append(di, hn::Add(px.lane_x, hn::Set(di, std::int32_t(row))), pass, bits, reads.pixel.data() + n);
    Append(di, hn::Sub(px.lane_x, hn::Set(di, x0)), pass, bits, reads.in_span.data() + n);
    n += __builtin_popcountll(bits);
  }
  reads.count = n;
}

// WideMaterialVaryings (shade_wide.h).
void MaterialVaryings(const MaterialSpanEnds& ends, const float* tw, int span_count, int from, MaterialReads& reads) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const auto last = hn::Set(di, span_count - 1);
  // Where every pixel between the first and the last passed the depth test, t_w is read as it
  // lies (tw has a vector's room past span_count), else gathered.
  const int first = reads.in_span[std::size_t(from)];
  const bool whole = reads.in_span[std::size_t(reads.count - 1)] - first == reads.count - 1 - from;
  for (int j = from; j < reads.count; j += lanes) {
    // The tail's lanes hold earlier spans' pixels: their index is kept within this span's t_w.
    V w;
    if (ends.tw_inline != InlineTw::None) {  // the pixel's t_v, from its index in the span
      const auto pixel = whole ? hn::Add(hn::Iota(di, 0), hn::Set(di, first + (j - from)))
                               : hn::Min(hn::Max(hn::LoadU(di, reads.in_span.data() + j), hn::Zero(di)), last);
      const V tv = LaneTv(ends.offset0, ends.inv_length, pixel);
      w = ends.tw_inline == InlineTw::Exact ? ExactTw(tv, ends.oow_a, ends.oow_b) : tv;
    } else {
      w = whole ? hn::LoadU(d, tw + first + (j - from))
                : hn::GatherIndex(d, tw, hn::Min(hn::Max(hn::LoadU(di, reads.in_span.data() + j), hn::Zero(di)), last));
    }
    for (int u = 0; u < ends.used_count; ++u) {
      const int k = ends.used[u];
      hn::StoreU(hn::Add(hn::Set(d, ends.start[k]), hn::Mul(w, hn::Set(d, ends.change[k]))), d, reads.varying[k].data() + j);
    }
  }
}

// Each lane's row's value in `table`: a permutation of its first vector of rows, or with kTwo a
// second of the next and a blend (the rows kernels' lookup: this one's and shade_wide_rows-inl.h's).
template <bool kTwo, class T>
HWY_INLINE hn::Vec<hn::Rebind<T, D>> RowValue(const T* table, hn::Vec<DI> row) {
  const hn::Rebind<T, D> d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const auto index = hn::IndicesFromVec(d, hn::And(row, hn::Set(di, lanes - 1)));
  const auto first = hn::TableLookupLanes(hn::Load(d, table), index);
  if constexpr (!kTwo) return first;
  const auto second = hn::TableLookupLanes(hn::Load(d, table + lanes), index);
  return hn::IfThenElse(hn::RebindMask(d, hn::Lt(row, hn::Set(di, lanes))), first, second);
}

template <bool kTwo>
void MaterialRowsStageOf(const SetupTriangle& t, const MaterialRows& rows, Image& frame, bool write_depth, MaterialReads& reads) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const int from = reads.count;
  int n = from;
  for (int j = 0; j < rows.pixels; j += lanes) {  // MaterialDepthTest's steps, each lane at its row
    const auto row = hn::Load(di, rows.row_of + j), i = hn::Load(di, rows.in_row + j);
    const auto at = hn::Add(RowValue<kTwo>(rows.index, row), i);
    const V x = hn::ConvertTo(d, hn::Add(RowValue<kTwo>(rows.x0, row), i)), y = RowValue<kTwo>(rows.y, row);
    const V z = StdClamp(PlaneAt(t.z, x, y), hn::Zero(d), hn::Set(d, 1.0f));
    const V below = hn::GatherIndex(d, frame.depth.data(), at);
    const M closer = hn::Lt(z, below);
    const M pass = hn::And(hn::FirstN(d, std::size_t(std::min(lanes, rows.pixels - j))), closer);
    const std::uint64_t bits = MaskBits(pass);
    if (bits == 0) continue;
    // Lanes past the last pixel repeat it, and so write its depth as it does.
    if (write_depth) hn::ScatterIndex(hn::IfThenElse(closer, z, below), d, frame.depth.data(), at);
    const auto pass_i = hn::RebindMask(di, pass);
    Append(d, z, pass, bits, reads.depth.data() + n);
    Append(di, at, pass_i, bits, reads.pixel.data() + n);
    Append(di, i, pass_i, bits, reads.in_span.data() + n);
    Append(di, row, pass_i, bits, reads.row.data() + n);
    n += __builtin_popcountll(bits);
  }
  reads.count = n;
  // MaterialVaryings' t_w and lerps, each lane its row's. The tail's lanes hold earlier pixels'
  // rows and indices, or none: they write the arrays' room only.
  for (int j = from; j < n; j += lanes) {
    const auto row = hn::LoadU(di, reads.row.data() + j), i = hn::LoadU(di, reads.in_span.data() + j);
    const V tv = LaneTv(RowValue<kTwo>(rows.offset0, row), RowValue<kTwo>(rows.inv_length, row), i);
    const V w = rows.tw == InlineTw::Exact ? ExactTw(tv, RowValue<kTwo>(rows.oow_a, row), RowValue<kTwo>(rows.oow_b, row)) : tv;
    for (int u = 0; u < rows.used_count; ++u) {
      const int k = rows.used[u];
      hn::StoreU(hn::Add(RowValue<kTwo>(rows.start[k], row), hn::Mul(w, RowValue<kTwo>(rows.change[k], row))), d,
                 reads.varying[k].data() + j);
    }
  }
}

// WideMaterialRows (shade_wide.h).
void MaterialRowsStage(const SetupTriangle& t, const MaterialRows& rows, Image& frame, bool write_depth, MaterialReads& reads) {
  if (rows.rows <= int(hn::Lanes(D()))) return MaterialRowsStageOf<false>(t, rows, frame, write_depth, reads);
  MaterialRowsStageOf<true>(t, rows, frame, write_depth, reads);
}

// WideMaterialPlaneVaryings (shade_wide.h): plane_varyings' values a vector at a time, each plane
// at the pixel as PlaneT::at evaluates it (PlaneAt), times 1 / the 1/w
// plane's value there with perspective. The tail's lanes, past the staged pixels, are written in
// the arrays' room.
void MaterialPlaneVaryings(const MaterialPlanes& planes, int x0, int y, int from, MaterialReads& reads) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const V fy = hn::Set(d, float(y)), one = hn::Set(d, 1.0f);
  for (int j = from; j < reads.count; j += lanes) {
    const V x = hn::ConvertTo(d, hn::Add(hn::Set(di, x0), hn::LoadU(di, reads.in_span.data() + j)));
    const V w = planes.perspective ? hn::Div(one, PlaneAt(planes.oow, x, fy)) : one;
    for (int k = 0; k < planes.count; ++k) {
      const V v = PlaneAt(planes.plane[k], x, fy);
      hn::StoreU(planes.perspective ? hn::Mul(v, w) : v, d, planes.out[k] + j);
    }
  }
}

// normal_mapped (core/lighting.cpp), phong.frag's normal texture block statement for statement:
// the tangent normalized, the bitangent cross(n, t) * w written out, m = texel * 2 - 1 with its x
// and y scaled, normalized, and normalize((t m.x + b m.y) + n m.z).
template <class Texel>
HWY_INLINE V3 NormalMapped(const V3& n, const MaterialReads& reads, const Texel& texel, float scale, int j) {
  const D d;
  auto input = [&](int k) { return hn::LoadU(d, reads.varying[MaterialReads::kInputs + k].data() + j); };
  const V3 t = Normalize({input(kTangentVarying), input(kTangentVarying + 1), input(kTangentVarying + 2)});
  const V w = input(kTangentVarying + 3);
  const V3 b = {hn::Mul(hn::Sub(hn::Mul(n.y, t.z), hn::Mul(n.z, t.y)), w), hn::Mul(hn::Sub(hn::Mul(n.z, t.x), hn::Mul(n.x, t.z)), w),
                hn::Mul(hn::Sub(hn::Mul(n.x, t.y), hn::Mul(n.y, t.x)), w)};
  const V two = hn::Set(d, 2.0f), one = hn::Set(d, 1.0f), s = hn::Set(d, scale);
  V3 mv = {hn::Sub(hn::Mul(texel(kNormal, 0, j), two), one), hn::Sub(hn::Mul(texel(kNormal, 1, j), two), one),
           hn::Sub(hn::Mul(texel(kNormal, 2, j), two), one)};
  mv.x = hn::Mul(mv.x, s), mv.y = hn::Mul(mv.y, s);
  mv = Normalize(mv);
  auto along = [&](V tc, V bc, V nc) { return hn::Add(hn::Add(hn::Mul(tc, mv.x), hn::Mul(bc, mv.y)), hn::Mul(nc, mv.z)); };
  return Normalize({along(t.x, b.x, n.x), along(t.y, b.y, n.y), along(t.z, b.z, n.z)});
}

// WideMaterialCoefficients (shade_wide.h): phong_at of base = (factor * texel) * colour, a texel
// of a slot not read being 1 (MaterialTexels), and the interpolated normal normalized and faced
// (not for rate:N's coarse pixels, which are not lit one by one).
void MaterialCoefficients(const MaterialInputs& m, const bool (&read)[kTextureSlots], bool flip, const MaterialReads& reads,
                          MaterialPixels& px) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d));
  const V one = hn::Set(d, 1.0f);
  auto texel = [&](int slot, int c, int j) { return read[slot] ? hn::LoadU(d, reads.texel[slot][c].data() + j) : one; };
  auto varying = [&](int k, int j) { return hn::LoadU(d, reads.varying[k].data() + j); };
  const bool has_mr = m.textures[kMetallicRoughness].image, has_occlusion = m.textures[kOcclusion].image;
  const V occlusion_keep = hn::Set(d, 1.0f - m.occlusion_strength), occlusion_strength = hn::Set(d, m.occlusion_strength);
  for (int j = 0; j < reads.count; j += lanes) {
    V metallic = hn::Set(d, m.metallic), one_minus_metallic = hn::Set(d, m.one_minus_metallic);
    V dielectric[3] = {hn::Set(d, m.dielectric_specular.x), hn::Set(d, m.dielectric_specular.y),
                       hn::Set(d, m.dielectric_specular.z)};
    V shininess = hn::Set(d, m.shininess);
    if (has_mr) {
      metallic = hn::Mul(hn::Set(d, m.metallic), texel(kMetallicRoughness, 2, j));
      one_minus_metallic = hn::Sub(one, metallic);
      dielectric[0] = dielectric[1] = dielectric[2] = hn::Mul(hn::Set(d, 0.04f), one_minus_metallic);
      const V r = hn::Mul(hn::Set(d, m.roughness), texel(kMetallicRoughness, 1, j)), alpha = hn::Mul(r, r);
      shininess = StdClamp(hn::Sub(hn::Div(hn::Set(d, 2.0f), hn::Mul(alpha, alpha)), hn::Set(d, 2.0f)), one,
                           hn::Set(d, 128.0f));
    }
    const V occlusion = has_occlusion ? hn::Add(occlusion_keep, hn::Mul(texel(kOcclusion, 0, j), occlusion_strength)) : one;
    for (int c = 0; c < 3; ++c) {
      V base = hn::Mul(hn::Set(d, m.factor[c]), texel(kBaseColour, c, j));
      if (reads.colour) base = hn::Mul(base, varying(MaterialReads::kInputs + kColourVarying + c, j));
      V ambient = hn::Mul(hn::Set(d, 0.05f), base);
      if (has_occlusion) ambient = hn::Mul(ambient, occlusion);
      ambient = hn::Add(ambient, hn::Mul(hn::Set(d, m.emissive[c]), texel(kEmissive, c, j)));
      hn::StoreU(ambient, d, px.ambient[c].data() + j);
      hn::StoreU(hn::Mul(base, one_minus_metallic), d, px.diffuse[c].data() + j);
      hn::StoreU(hn::Add(dielectric[c], hn::Mul(base, metallic)), d, px.specular[c].data() + j);
    }
    hn::StoreU(shininess, d, px.shininess.data() + j);
    hn::StoreU(hn::LoadU(di, reads.pixel.data() + j), di, px.pixel.data() + j);
    // Pixels that take staged sums (rate:N's, gouraud's: CoarseMaterialColours) are not lit: they
    // were given no normal or position.
    if (reads.staged_sums) continue;
    for (int c = 0; c < 3; ++c) hn::StoreU(varying(MaterialReads::kPosition + c, j), d, px.position[c].data() + j);
    V3 n = Normalize({varying(MaterialReads::kNormal, j), varying(MaterialReads::kNormal + 1, j), varying(MaterialReads::kNormal + 2, j)});
    if (read[kNormal]) n = NormalMapped(n, reads, texel, m.normal_scale, j);
    if (flip) n = {hn::Neg(n.x), hn::Neg(n.y), hn::Neg(n.z)};
    hn::StoreU(n.x, d, px.normal[0].data() + j);
    hn::StoreU(n.y, d, px.normal[1].data() + j);
    hn::StoreU(n.z, d, px.normal[2].data() + j);
  }
  px.count = reads.count;
}

// phong_as of each of the first px.count staged textured pixels (their normals final, their
// coefficients their own), K vectors at a time, into px.colour.
template <bool kOrtho, int K>
HWY_NOINLINE void LightMaterialVectors(const ShadeContext& ctx, MaterialPixels& px, std::size_t at) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  V3 n[K], p[K], c[K];
  for (int k = 0; k < K; ++k) {
    const std::size_t i = at + std::size_t(k) * lanes;
    n[k] = {hn::LoadU(d, px.normal[0].data() + i), hn::LoadU(d, px.normal[1].data() + i), hn::LoadU(d, px.normal[2].data() + i)};
    p[k] = {hn::LoadU(d, px.position[0].data() + i), hn::LoadU(d, px.position[1].data() + i),
            hn::LoadU(d, px.position[2].data() + i)};
  }
  Phong<kOrtho, K>(LaneMaterials{px, at}, *ctx.lights, n, p, c);
  for (int k = 0; k < K; ++k) {
    const std::size_t i = at + std::size_t(k) * lanes;
    hn::StoreU(c[k].x, d, px.colour[0].data() + i);
    hn::StoreU(c[k].y, d, px.colour[1].data() + i);
    hn::StoreU(c[k].z, d, px.colour[2].data() + i);
    if (px.pack8 && px.blend_alpha) {
      const hn::Vec<DI> under = hn::LoadU(DI(), px.under.data() + i);
      hn::StoreU(BlendPackRgba8(c[k], under, hn::LoadU(d, px.blend_alpha + i)), DI(), px.packed.data() + i);
    } else if (px.pack8) {
      hn::StoreU(PackRgba8(c[k]), DI(), px.packed.data() + i);
    }
  }
}

// WideCoarseSpanSums (shade_wide.h): coarse_colour's sums of every pixel of the span, a vector at a time
// as CoarsePixels takes its colours (each lane's segment and the next by permutations of vectors
// loaded at the vector's first segment, the points' sums read where CoarseLightSums left them): into
// the staged pixels' places where all of the span's pixels passed, else apart and then gathered by
// the staged pixels' indices in the span.
void CoarseSpanSums(const CoarseSums& sums, const float* tw, int count, int from, MaterialReads& reads) {
  const D d;
  const DI di;
  const int lanes = int(hn::Lanes(d)), rate = sums.rate, points = sums.points, last = count - 1;
  for (int q = 0; q < 6; ++q)
    if (reads.span_sums[q].size() < std::size_t(count + lanes)) reads.span_sums[q].resize(2 * std::size_t(count + lanes));
  const float *point_tw = sums.tw, *inv = sums.inv;  // a vector's room past the points for the loads below
  const int shift = __builtin_ctz(unsigned(rate));  // rate:2, 4, 8
  const auto segment = hn::ShiftRightSame(hn::Iota(di, 0), shift);
  const auto this_point = hn::IndicesFromVec(d, segment);
  const auto next_point = hn::IndicesFromVec(d, hn::Add(segment, hn::Set(di, 1)));
  const auto last_pixel = hn::Set(di, last);
  // Where all of the span's pixels passed, straight into their places (a vector's room past them).
  const int staged = reads.count - from;
  float* to[6];
  for (int q = 0; q < 6; ++q) to[q] = staged == count ? reads.light_sums[q].data() + from : reads.span_sums[q].data();
  for (int i = 0; i < count; i += lanes) {
    const auto pixel = hn::Add(hn::Iota(di, 0), hn::Set(di, i));
    const std::size_t first = std::size_t(i / rate);
    const M inside = hn::FirstN(d, std::size_t(std::min(lanes, count - i)));
    const V pixel_tw = hn::MaskedLoad(inside, d, tw + i);
    const V tw0 = hn::TableLookupLanes(hn::LoadU(d, &point_tw[first]), this_point);
    const V along = hn::Mul(hn::Sub(pixel_tw, tw0), hn::TableLookupLanes(hn::LoadU(d, &inv[first]), this_point));
    const M point = hn::RebindMask(d, hn::Eq(hn::And(pixel, hn::Set(di, rate - 1)), hn::Zero(di)));
    const M final_pixel = hn::RebindMask(d, hn::Eq(pixel, last_pixel));
    for (int q = 0; q < 6; ++q) {
      const V here = hn::LoadU(d, sums.sums[q] + first);
      const V s0 = hn::TableLookupLanes(here, this_point), s1 = hn::TableLookupLanes(here, next_point);
      const V between = hn::Add(s0, hn::Mul(along, hn::Sub(s1, s0)));
      const V value = hn::IfThenElse(point, s0, hn::IfThenElse(final_pixel, hn::Set(d, sums.sums[q][points - 1]), between));
      hn::StoreU(value, d, to[q] + i);
    }
  }
  if (staged == count) return;
  for (int q = 0; q < 6; ++q) {
    float* out = reads.light_sums[q].data();
    const float* span = reads.span_sums[q].data();
    for (int j = from; j < reads.count; j += lanes) {  // lanes past the staged pixels read pixel 0
      const auto at = hn::IfThenElseZero(hn::FirstN(di, std::size_t(reads.count - j)), hn::LoadU(di, reads.in_span.data() + j));
      hn::StoreU(hn::GatherIndex(d, span, at), d, out + j);
    }
  }
}

// WideCoarseColours (shade_wide.h): coarse_colour's and gouraud_colour's (k_a + k_d L_d) + k_s L_s
// of each channel, and with px.pack8 the 8-bit pixels (a NaN channel 0, as PackRgba8 makes it),
// blended over those under them by px.blend_alpha where it is given, as LightMaterialVectors blends.
void CoarseMaterialColours(const MaterialReads& reads, MaterialPixels& px) {
  const D d;
  const int lanes = int(hn::Lanes(d));
  for (int j = 0; j < px.count; j += lanes) {
    V c[3];
    for (int k = 0; k < 3; ++k) {
      const V ka = hn::LoadU(d, px.ambient[k].data() + j), kd = hn::LoadU(d, px.diffuse[k].data() + j);
      const V ks = hn::LoadU(d, px.specular[k].data() + j);
      const V ld = hn::LoadU(d, reads.light_sums[k].data() + j), ls = hn::LoadU(d, reads.light_sums[3 + k].data() + j);
      c[k] = hn::Add(hn::Add(ka, hn::Mul(kd, ld)), hn::Mul(ks, ls));
      hn::StoreU(c[k], d, px.colour[k].data() + j);
    }
    if (px.pack8 && px.blend_alpha) {
      const hn::Vec<DI> under = hn::LoadU(DI(), px.under.data() + j);
      hn::StoreU(BlendPackRgba8(V3{c[0], c[1], c[2]}, under, hn::LoadU(d, px.blend_alpha + j)), DI(), px.packed.data() + j);
    } else if (px.pack8) {
      hn::StoreU(PackRgba8(V3{c[0], c[1], c[2]}), DI(), px.packed.data() + j);
    }
  }
}

void LightMaterialPixels(const ShadeContext& ctx, MaterialPixels& px) {
  const std::size_t lanes = hn::Lanes(D()), n = std::size_t(px.count);
  std::size_t at = 0;
  for (; at + kLitTogether * lanes <= n; at += kLitTogether * lanes)
    ctx.orthographic ? LightMaterialVectors<true, kLitTogether>(ctx, px, at) : LightMaterialVectors<false, kLitTogether>(ctx, px, at);
  for (; at < n; at += lanes)  // the rest a vector at a time, its last lanes in the arrays' room past count
    ctx.orthographic ? LightMaterialVectors<true, 1>(ctx, px, at) : LightMaterialVectors<false, 1>(ctx, px, at);
}
