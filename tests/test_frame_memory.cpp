// The frame arrays' memory (core/frame_memory.h): the heap by default, shared blocks where asked,
// freed blocks given again, and another process's file adopted so that both see one memory.
#include <gtest/gtest.h>

#include <unistd.h>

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
  std::uint64_t id = 0;
  {
    FrameArray<glm::vec4> first;
    share_array(first, 4096);
    id = shared_block_at(first.data())->id;
  }
  FrameArray<glm::vec4> second;
  share_array(second, 4000);
  // A pooled block (the first's, or one of the same size that earlier arrays let go), not a fresh
  // one, whose id would be above every earlier block's and whose pages would fault in again.
  EXPECT_LE(shared_block_at(second.data())->id, id);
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
