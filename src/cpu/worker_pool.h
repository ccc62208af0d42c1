// Threads kept for the life of a renderer, so that the many short parallel steps of a frame
// (transform, set-up and raster per instance and batch) do not each start and join threads: on
// this 2-vCPU VM a fresh thread (and the idle vCPU it wakes) cost tens of microseconds per step,
// which for MetalRoughSpheresNoTextures (123 instances, 246 steps a frame) made two threads
// slower than one. A worker spins briefly after each step before it sleeps, so that the next step
// of the same frame finds it awake.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pcphong {

class WorkerPool {
 public:
  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

  // Runs f(worker) for every worker in [0, workers): worker 0 on the calling thread, the others on
  // the pool's threads (started on first use). Returns when all have returned.
  void run(int workers, const std::function<void(int)>& f);

 private:
  void loop(int index, std::uint64_t seen);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<std::uint64_t> generation_{0};  // one step per increment
  std::atomic<int> pending_{0};               // pool threads still in the current step
  const std::function<void(int)>* job_ = nullptr;
  int workers_ = 0;
  bool stop_ = false;
};

}  // namespace pcphong
