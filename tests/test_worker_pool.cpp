// The worker pool runs a step on every worker, and PieceQueue deals each piece of a step exactly
// once, a worker's own block first.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "cpu/worker_pool.h"

namespace pcphong {
namespace {

TEST(PieceQueue, DealsEveryPieceOnceOwnBlockFirst) {
  for (std::size_t pieces : {0u, 1u, 3u, 8u, 34u}) {
    PieceQueue queue(pieces, 2);
    std::vector<std::size_t> first, second;
    std::size_t p = 0;
    for (int k = 0; k < 2 && queue.next(0, p); ++k) first.push_back(p);  // worker 0: its block, in order
    while (queue.next(1, p)) second.push_back(p);                        // worker 1: its block, then the rest
    while (queue.next(0, p)) first.push_back(p);
    std::vector<int> taken(pieces, 0);
    for (std::size_t q : first) ++taken[q];
    for (std::size_t q : second) ++taken[q];
    for (std::size_t q = 0; q < pieces; ++q) EXPECT_EQ(taken[q], 1) << pieces << " " << q;
    if (pieces == 8) {  // blocks [0, 4) and [4, 8): worker 1 takes its own, then what worker 0 left
      EXPECT_EQ(first, (std::vector<std::size_t>{0, 1}));
      EXPECT_EQ(second, (std::vector<std::size_t>{4, 5, 6, 7, 2, 3}));
    }
  }
}

TEST(PieceQueue, SharedByThreadsOfThePool) {
  WorkerPool pool;
  constexpr std::size_t kPieces = 1000;
  for (int round = 0; round < 20; ++round) {
    PieceQueue queue(kPieces, 2);
    std::vector<std::atomic<int>> taken(kPieces);
    pool.run(2, [&](int worker) {
      for (std::size_t p; queue.next(worker, p);) taken[p].fetch_add(1);
    });
    for (std::size_t p = 0; p < kPieces; ++p) ASSERT_EQ(taken[p].load(), 1) << round << " " << p;
  }
}

}  // namespace
}  // namespace pcphong
