// Coverage: snapping, edge functions, the tie rule, and the span finder against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cpu/raster.h"
#include "cpu/setup.h"
#include "cpu/shade_wide.h"

namespace pcphong {
namespace {

WindowVertex at(float x, float y) {
  WindowVertex v;
  v.x = x;
  v.y = y;
  return v;
}

// Brute-force half-space coverage of one pixel centre.
bool covers(const SetupTriangle& t, int px, int py) {
  for (const CoverageEdge& e : t.e)
    if (e.a * (256 * std::int64_t(px)) + e.b * (256 * std::int64_t(py)) + e.c < 0) return false;
  return true;
}

std::vector<int> coverage_counts(const std::vector<SetupTriangle>& tris, int w, int h) {
  std::vector<int> count(std::size_t(w * h), 0);
  for (const SetupTriangle& t : tris)
    for (int y = 0; y < h; ++y) {
      const PixelRange r = covered_range(t, y, 0, w);
      for (int x = r.x0; x < r.x1; ++x) ++count[std::size_t(y * w + x)];
    }
  return count;
}

TEST(Snap, RoundsHalfToEvenOnTheSubpixelGrid) {
  // (x - 0.5) * 256: 0.5 + 0.5/256 -> 0.5 units, rounds to 0 (even); 1.5/256 -> 2.
  EXPECT_EQ(snap(0.5f + 0.5f / 256.0f, 0.5f).x, 0);
  EXPECT_EQ(snap(0.5f + 1.5f / 256.0f, 0.5f).x, 2);
  EXPECT_EQ(snap(0.5f + 2.5f / 256.0f, 0.5f).x, 2);
  EXPECT_EQ(snap(10.5f, 3.5f).x, 2560);
  EXPECT_EQ(snap(10.5f, 3.5f).y, 768);
}

TEST(TieRule, LeftAndBottomEdgesInRightAndTopOut) {
  // A square of two triangles whose edges pass exactly through pixel centres (x + 0.5, y + 0.5).
  SetupTriangle t;
  ASSERT_TRUE(setup_triangle(at(2.5f, 2.5f), at(6.5f, 2.5f), at(2.5f, 6.5f), false, CullMode::Back, t));
  EXPECT_TRUE(covers(t, 2, 2));   // bottom-left corner: on the bottom and left edges
  EXPECT_TRUE(covers(t, 4, 2));   // on the bottom edge
  EXPECT_TRUE(covers(t, 2, 4));   // on the left edge
  EXPECT_FALSE(covers(t, 6, 2));  // bottom-right corner: on the right (hypotenuse) edge
  EXPECT_FALSE(covers(t, 4, 4));  // on the hypotenuse, which faces up and right: out
  EXPECT_FALSE(covers(t, 2, 6));  // top corner
}

TEST(TieRule, SharedEdgeCoversEachPixelOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 32.0f);
  for (int trial = 0; trial < 200; ++trial) {
    // Two triangles on either side of a shared edge pq, with vertices on pixel centres half the
    // time to force ties. s is mirrored through the edge's midpoint when it falls on r's side.
    WindowVertex p = at(u(rng), u(rng)), q = at(u(rng), u(rng)), r = at(u(rng), u(rng)), s = at(u(rng), u(rng));
    for (WindowVertex* v : {&p, &q, &r, &s})
      if (trial % 2) { v->x = std::floor(v->x) + 0.5f; v->y = std::floor(v->y) + 0.5f; }
    auto side = [&](const WindowVertex& v) { return (q.x - p.x) * (v.y - p.y) - (q.y - p.y) * (v.x - p.x); };
    if (side(r) * side(s) > 0) s = at(p.x + q.x - s.x, p.y + q.y - s.y);
    SetupTriangle a, b;
    const bool ha = setup_triangle(p, q, r, false, CullMode::None, a);
    const bool hb = setup_triangle(q, p, s, false, CullMode::None, b);
    std::vector<SetupTriangle> tris;
    if (ha) tris.push_back(a);
    if (hb) tris.push_back(b);
    for (int c : coverage_counts(tris, 32, 32)) ASSERT_LE(c, 1) << "trial " << trial;
  }
}

TEST(TieRule, FanAroundAVertexOnAPixelCentreCoversItOnce) {
  // Eight triangles around the centre of pixel (8, 8): exactly one of them covers it.
  const WindowVertex c = at(8.5f, 8.5f);
  std::vector<SetupTriangle> tris;
  for (int k = 0; k < 8; ++k) {
    const double a0 = k * 0.785398, a1 = (k + 1) * 0.785398;
    SetupTriangle t;
    if (setup_triangle(c, at(8.5f + 5 * float(std::cos(a0)), 8.5f + 5 * float(std::sin(a0))),
                       at(8.5f + 5 * float(std::cos(a1)), 8.5f + 5 * float(std::sin(a1))), false, CullMode::Back, t))
      tris.push_back(t);
  }
  ASSERT_EQ(tris.size(), 8u);
  EXPECT_EQ(coverage_counts(tris, 16, 16)[8 * 16 + 8], 1);
}

TEST(Raster, CoveredRangeEqualsBruteForceHalfSpaceTest) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-8.0f, 72.0f);
  for (int trial = 0; trial < 300; ++trial) {
    SetupTriangle t;
    if (!setup_triangle(at(u(rng), u(rng)), at(u(rng), u(rng)), at(u(rng), u(rng)), false, CullMode::None, t)) continue;
    for (int y = 0; y < 64; ++y) {
      const PixelRange r = covered_range(t, y, 0, 64);
      for (int x = 0; x < 64; ++x) ASSERT_EQ(x >= r.x0 && x < r.x1, covers(t, x, y)) << trial << " " << x << "," << y;
    }
  }
}

// RowCoverage steps each edge's bound from row to row: the same ranges covered_range divides out,
// from any first row, for triangles large and thin (steps of many pixels a row, edges near
// horizontal and vertical), with vertices on pixel centres a third of the time (ties), and
// clipped to a box of columns.
TEST(Raster, RowCoverageStepsToCoveredRangeRowByRow) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-40.0f, 300.0f), thin(0.0f, 3.0f);
  int rows = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    WindowVertex p = at(u(rng), u(rng)), q = at(u(rng), u(rng)), r = at(u(rng), u(rng));
    if (trial % 4 == 1) q = at(p.x + thin(rng), q.y), r = at(p.x + thin(rng), r.y);  // tall and thin
    if (trial % 4 == 2) q = at(q.x, p.y + thin(rng)), r = at(r.x, p.y + thin(rng));  // wide and flat
    if (trial % 3 == 0)
      for (WindowVertex* v : {&p, &q, &r}) v->x = std::floor(v->x) + 0.5f, v->y = std::floor(v->y) + 0.5f;
    SetupTriangle t;
    if (!setup_triangle(p, q, r, false, CullMode::None, t)) continue;
    const int lo_x = trial % 5 == 0 ? 20 : -64, hi_x = trial % 5 == 0 ? 90 : 400;
    for (const int first : {t.row0 - 2, t.row0, t.row0 + 3}) {
      RowCoverage coverage(t, first);
      for (int y = first; y < t.row1 + 2; ++y, ++rows) {
        const PixelRange stepped = coverage.next(lo_x, hi_x), divided = covered_range(t, y, lo_x, hi_x);
        const bool empty = stepped.x0 >= stepped.x1;
        ASSERT_EQ(empty, divided.x0 >= divided.x1) << trial << " row " << y;
        if (!empty) {
          ASSERT_EQ(stepped.x0, divided.x0) << trial << " row " << y;
          ASSERT_EQ(stepped.x1, divided.x1) << trial << " row " << y;
        }
      }
    }
  }
  EXPECT_GT(rows, 100000);
}

// A thread's share of rows (cpu_renderer.cpp): a triangle is set up by every thread whose bands
// its rows touch, and counted by exactly one of them, for any thread count.
TEST(Setup, RowSharesTouchTheirOwnBandsAndCountEachTriangleOnce) {
  constexpr int kShift = 2;  // bands of 4 rows
  for (int threads = 1; threads <= 5; ++threads)
    for (std::int64_t y0 = -6; y0 < 40; ++y0)
      for (std::int64_t y1 = y0; y1 < y0 + 30; ++y1) {
        int counted = 0;
        for (int w = 0; w < threads; ++w) {
          const RowShare share{kShift, threads, w};
          bool owns_a_row = false;
          for (std::int64_t y = y0; y <= y1; ++y) owns_a_row |= share.owns(share.band(y));
          ASSERT_EQ(share.touches(y0, y1), owns_a_row) << threads << " " << w << " " << y0 << " " << y1;
          if (share.counts(y0)) {
            ++counted;
            EXPECT_TRUE(share.touches(y0, y1));  // the thread that counts it draws it
          }
        }
        ASSERT_EQ(counted, 1) << threads << " " << y0 << " " << y1;
      }
}

// The same with the bands dealt by an owner table (band_owners), as the renderer deals them from
// the threads' shares; beyond the table the modulo rule holds.
TEST(Setup, RowSharesOfAnOwnerTableTouchTheirOwnBandsAndCountEachTriangleOnce) {
  constexpr int kShift = 2;
  for (const std::vector<double>& shares : std::vector<std::vector<double>>{{0.5, 0.5}, {0.8, 0.2}, {0.3, 0.7}, {0.2, 0.3, 0.5}}) {
    const std::vector<std::uint8_t> owner = band_owners(7, shares);
    const int threads = int(shares.size());
    for (std::int64_t y0 = -6; y0 < 50; ++y0)
      for (std::int64_t y1 = y0; y1 < y0 + 30; ++y1) {
        int counted = 0;
        for (int w = 0; w < threads; ++w) {
          const RowShare share{kShift, threads, w, owner.data(), std::int64_t(owner.size())};
          bool owns_a_row = false;
          for (std::int64_t y = y0; y <= y1; ++y) owns_a_row |= share.owns(share.band(y));
          ASSERT_EQ(share.touches(y0, y1), owns_a_row) << shares[0] << " " << w << " " << y0 << " " << y1;
          if (share.counts(y0)) {
            ++counted;
            EXPECT_TRUE(share.touches(y0, y1));
          }
        }
        ASSERT_EQ(counted, 1) << shares[0] << " " << y0 << " " << y1;
      }
  }
}

// Equal shares deal the bands out in turn; uneven ones give each thread its share, spread out.
TEST(Setup, BandOwnersFollowTheShares) {
  for (int threads = 1; threads <= 4; ++threads) {
    const std::vector<std::uint8_t> owner = band_owners(40, std::vector<double>(std::size_t(threads), 1.0 / threads));
    for (std::size_t b = 0; b < owner.size(); ++b) ASSERT_EQ(owner[b], b % std::size_t(threads)) << threads;
  }
  const std::vector<std::uint8_t> owner = band_owners(100, {0.7, 0.3});
  EXPECT_EQ(std::count(owner.begin(), owner.end(), 0), 70);
  for (std::size_t b = 0; b + 3 < owner.size(); ++b)  // never more than three of thread 0's in a row
    EXPECT_TRUE(owner[b] == 1 || owner[b + 1] == 1 || owner[b + 2] == 1 || owner[b + 3] == 1) << b;
}

TEST(Setup, ZeroSnappedAreaIsDropped) {
  SetupTriangle t;
  // Collinear after snapping: the third vertex is 1/1024 px off the line.
  EXPECT_FALSE(setup_triangle(at(1.0f, 1.0f), at(9.0f, 1.0f), at(5.0f, 1.0f + 1.0f / 1024.0f), false, CullMode::None, t));
}

TEST(Setup, NonFiniteOrOverflowingWindowPositionsDiscardTheTriangle) {
  // Found by the fuzzer: clip arithmetic on extreme inputs can yield such vertices, and their
  // fixed-point products overflowed 64 bits.
  SetupTriangle t;
  EXPECT_FALSE(setup_triangle(at(1, 1), at(std::nanf(""), 1), at(1, 9), false, CullMode::None, t));
  EXPECT_FALSE(setup_triangle(at(1, 1), at(9, 1), at(1, std::numeric_limits<float>::infinity()), false, CullMode::None, t));
  EXPECT_FALSE(setup_triangle(at(1, 1), at(3e9f, 1), at(1, 9), false, CullMode::None, t));
  EXPECT_TRUE(setup_triangle(at(1, 1), at(4e6f, 1), at(1, 9), false, CullMode::None, t));
}

TEST(Setup, BackFacesCulledAndMirroredInstancesFlipTheWinding) {
  SetupTriangle t;
  const WindowVertex a = at(1, 1), b = at(9, 1), c = at(1, 9);
  EXPECT_TRUE(setup_triangle(a, b, c, false, CullMode::Back, t));  // counter-clockwise: front
  EXPECT_FALSE(setup_triangle(a, c, b, false, CullMode::Back, t)); // clockwise: back
  EXPECT_TRUE(setup_triangle(a, c, b, true, CullMode::Back, t));   // mirrored: clockwise is front
  ASSERT_TRUE(setup_triangle(a, c, b, false, CullMode::None, t));
  EXPECT_FALSE(t.front_facing);
}

// The wide filter (setup_wide.cpp) answers as set-up's scalar tests on every triangle it decides,
// and decides every one inside the view volume of extent below 64 px: random triangles of a
// fraction of a pixel to 80 px, their vertices on the 1/256 grid, half of them on a grid of half
// pixels, so that edges run through pixel centres (the tie rule) and boxes start and end on them;
// either winding, mirrored or not, culled or not, and some with a vertex outside the view volume;
// and it drops those in one band of another thread's (in_another_band, setup.cpp), for shares
// of bands of 2 to 32 rows, by modulo and by an owner table, below band 64 and beyond it.
TEST(Setup, WideFilterAnswersAsTheScalarTestsOnEveryTriangleItDecides) {
  std::vector<std::string> builds = {"sse4"};  // the lane-by-lane build: every target but AVX2's
  for (const std::string& t : available_simd_targets())
    if (t == "avx2") builds.push_back(t);
  std::mt19937 rng(7);
  const int extents[] = {64, 300, 1024, 4096, 20000};
  for (const std::string& build : builds) {
    const SetupFilter filter = setup_filter_for(build);
    ASSERT_NE(filter, nullptr) << build;
    std::size_t dropped = 0, kept = 0, undecided = 0, elsewhere = 0;
    const std::vector<std::uint8_t> owners = band_owners(40, {0.7, 0.3});
    for (int block = 0; block < 20000; ++block) {
      RowShare share;  // every row, or one of two or three threads' bands
      if (block % 4 != 0) {
        share.band_shift = 1 + int(rng() % 5);
        share.stride = 2 + int(rng() % 2);
        share.offset = int(rng() % std::uint32_t(share.stride));
        if (share.stride == 2 && rng() % 2) {
          share.owner = owners.data();
          share.bands = std::int64_t(owners.size());
        }
      }
      std::uint32_t indices[3 * kFilterBlock];
      SnappedVertex snapped[3 * kFilterBlock];
      const bool mirrored = rng() & 1;
      const CullMode cull = rng() & 2 ? CullMode::Back : CullMode::None;
      for (int i = 0; i < 3 * kFilterBlock; ++i)  // vertex j of triangle t is vertex j * 8 + t
        indices[i] = std::uint32_t(i % 3 * kFilterBlock + i / 3);
      for (int t = 0; t < kFilterBlock; ++t) {
        const int extent = extents[rng() % 5], ox = int(rng() % 60) * 256 - 512, oy = int(rng() % 160) * 256 - 512;
        const bool halves = rng() & 1;
        for (int j = 0; j < 3; ++j) {
          auto coordinate = [&](int o) { return o + (halves ? int(rng() % (extent / 128 + 1)) * 128 : int(rng() % extent)); };
          SnappedVertex& v = snapped[j * kFilterBlock + t];
          v = {coordinate(ox), coordinate(oy)};
        }
        if (rng() % 16 == 0) snapped[int(rng() % 3) * kFilterBlock + t].x = kNotSnapped;
      }
      const FilterResult r = filter(indices, snapped, mirrored, cull, filter_share(share));
      for (int t = 0; t < kFilterBlock; ++t) {
        const SnappedVertex* v[3] = {&snapped[t], &snapped[kFilterBlock + t], &snapped[2 * kFilterBlock + t]};
        const bool inside = v[0]->x != kNotSnapped && v[1]->x != kNotSnapped && v[2]->x != kNotSnapped;
        const auto [lx, hx] = std::minmax({v[0]->x, v[1]->x, v[2]->x});
        const auto [ly, hy] = std::minmax({v[0]->y, v[1]->y, v[2]->y});
        const bool decided = (r.decided >> t) & 1, keeps = (r.kept >> t) & 1;
        const std::int64_t band = share.band(v[0]->y >> 8);  // arithmetic shifts: floor(y / 256)
        if (inside && band < 64 && band == share.band(v[1]->y >> 8) && band == share.band(v[2]->y >> 8) &&
            !share.owns(band)) {
          ASSERT_FALSE(keeps) << build << " block " << block << " lane " << t << ": band " << band;
          ++elsewhere;
          continue;
        }
        ASSERT_EQ(decided, inside && hx - lx < 1 << 14 && hy - ly < 1 << 14) << build << " block " << block << " lane " << t;
        if (!decided) {
          ASSERT_TRUE(keeps) << build << " block " << block << " lane " << t;
          ++undecided;
          continue;
        }
        // The same triangle through set-up's scalar code: window positions that snap to these.
        auto window = [](const SnappedVertex& s) { return at(float(s.x) / 256.0f + 0.5f, float(s.y) / 256.0f + 0.5f); };
        SetupTriangle out;
        const bool survives = setup_triangle(window(*v[0]), window(*v[1]), window(*v[2]), mirrored, cull, out);
        ASSERT_EQ(keeps, survives) << build << " block " << block << " lane " << t << ": (" << v[0]->x << ", " << v[0]->y
                                   << ") (" << v[1]->x << ", " << v[1]->y << ") (" << v[2]->x << ", " << v[2]->y << ")";
        ++(keeps ? kept : dropped);
      }
    }
    // Every kind of lane was met many times.
    EXPECT_GT(dropped, 20000u) << build;
    EXPECT_GT(kept, 20000u) << build;
    EXPECT_GT(undecided, 10000u) << build;
    EXPECT_GT(elsewhere, 20000u) << build;
  }
}

TEST(Setup, ViewportTransformOfOriginalAndClipperVertices) {
  ClipVertex v;
  v.clip = glm::vec4(0.25f, -0.5f, 0.0f, 1.0f);
  WindowVertex w;
  to_window(v, ViewportRect{0, 0, 640, 480}, w);
  EXPECT_FLOAT_EQ(w.x, 400.0f);
  EXPECT_FLOAT_EQ(w.y, 120.0f);
  EXPECT_FLOAT_EQ(w.z, 0.5f);
  v.made_by_clipper = true;
  to_window(v, ViewportRect{0, 0, 640, 480}, w);
  EXPECT_FLOAT_EQ(w.x, 400.0f);
}

}  // namespace
}  // namespace pcphong
