// The frame arrays' memory (core/frame_memory.h): the heap by default, shared blocks where asked,
// freed blocks given again, and another process's file adopted so that both see one memory.
#include <gtest/gtest.h>

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace pcphong {
namespace {

TEST(FrameMemory, AFrameIsOnTheHeapUnlessAnIsolatedRendererSharesIt) {
  Image heap(64, 48);
  EXPECT_FALSE(shared_block_at(heap.depth.data()));
  FrameArray<float> shared;
  share_array(shared, 1000);
  ASSERT_EQ(shared.size(), 1000u);
  const auto block = shared_block_at(shared.data());
  ASSERT_TRUE(block);
  EXPECT_GE(block->bytes, 1000 * sizeof(float));
  share_array(shared, 500);  // fits: the same block
  EXPECT_EQ(shared_block_at(shared.data())->id, block->id);
}

TEST(FrameMemory, AFreedBlockIsGivenToTheNextSharedArray) {
  // Earlier tests in this process leave blocks in the pool (at most 16), and any of them large
  // enough could serve the arrays below: taken out first, so that the pool holds none that fits
  // (the test had depended on which tests ran before it in one process).
  std::vector<FrameArray<glm::vec4>> drained(16);
  for (FrameArray<glm::vec4>& a : drained) share_array(a, 4096);
  std::uint64_t id = 0;
  {
    FrameArray<glm::vec4> first;
    share_array(first, 4096);
    id = shared_block_at(first.data())->id;
  }
  FrameArray<glm::vec4> second;
  share_array(second, 4000);
  // The first's block again, not a fresh one, whose pages would fault in again.
  EXPECT_EQ(shared_block_at(second.data())->id, id);
}

TEST(FrameMemory, AnAdoptedFileIsTheSameMemory) {
  FrameArray<float> parent;
  share_array(parent, 2048);
  const SharedBlock block = *shared_block_at(parent.data());
  FrameArray<float> worker;
  {
    AdoptSharedFile adopt(dup(block.fd), block.bytes);
    worker.reserve(block.bytes / sizeof(float));
  }
  ASSERT_NE(worker.data(), parent.data());  // another mapping of the same file
  worker.assign(2048, 0.0f);
  worker[7] = 42.0f;
  EXPECT_EQ(parent[7], 42.0f);
  FrameArray<float>().swap(worker);  // the adopted mapping goes; the parent's block stays
  EXPECT_FALSE(shared_block_at(worker.data()));
  parent[8] = 1.0f;
  EXPECT_EQ(parent[8], 1.0f);
}

}  // namespace
}  // namespace pcphong

namespace pcphong {
namespace {

// to_unorm8 rounds v * 255 by adding and taking away 2^23 (image.cpp): the same integer as
// nearbyint, ties to even, for every float in (0, 1) (checked exhaustively once, 0 of 2^30 apart;
// here every 61st float and both neighbours of each tie k + 1/2).
TEST(FrameFormats, To8BitRoundsAsNearbyint) {
  auto expected = [](float v) { return int(std::nearbyint(v * 255.0f)); };
  for (std::uint32_t bits = 1; bits < 0x3F800000u; bits += 61) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(int(to_unorm8(v)), expected(v)) << v;
  }
  for (int k = 0; k < 255; ++k) {
    const float tie = (float(k) + 0.5f) / 255.0f;
    for (const float v : {std::nextafter(tie, 0.0f), tie, std::nextafter(tie, 1.0f)}) ASSERT_EQ(int(to_unorm8(v)), expected(v)) << v;
  }
  EXPECT_EQ(to_unorm8(0.0f), 0);
  EXPECT_EQ(to_unorm8(std::nanf("")), 0);
  EXPECT_EQ(to_unorm8(1.0f), 255);
}

}  // namespace
}  // namespace pcphong
