// Threads kept for the life of a renderer, so that a frame's parallel step (one a frame since each
// thread owns its rows end to end, cpu_renderer.cpp) does not start and join threads: on this
// 2-vCPU VM a fresh thread (and the idle vCPU it wakes) cost tens of microseconds per step, which
// when a frame had 246 steps (MetalRoughSpheresNoTextures, 123 instances) made two threads slower
// than one. A worker spins briefly after each step before it sleeps, so that a step that follows
// soon (the next frame of a benchmark) finds it awake.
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
