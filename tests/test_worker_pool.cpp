// The worker pool runs a step once on each of the step's workers, and on no other.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "cpu/worker_pool.h"

namespace pcphong {
namespace {

TEST(WorkerPool, RunsEveryWorkerOncePerStep) {
  WorkerPool pool;
  for (int round = 0; round < 50; ++round) {
    const int workers = 1 + round % 4;  // the pool grows and steps use fewer workers than it has
    std::vector<std::atomic<int>> ran(4);
    pool.run(workers, [&](int worker) { ran[std::size_t(worker)].fetch_add(1); });
    for (int w = 0; w < 4; ++w) ASSERT_EQ(ran[std::size_t(w)].load(), w < workers ? 1 : 0) << round << " " << w;
  }
}

}  // namespace
}  // namespace pcphong
