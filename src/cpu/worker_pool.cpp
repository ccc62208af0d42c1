#include "cpu/worker_pool.h"

#include <algorithm>
#include <chrono>

namespace pcphong {
namespace {

// How long an idle worker keeps looking for the next step before it sleeps.
constexpr auto kSpin = std::chrono::microseconds(200);

}  // namespace

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(int workers, const std::function<void(int)>& f) {
  if (workers <= 1) {
    f(0);
    return;
  }
  while (int(threads_.size()) < workers - 1)  // a new thread waits for the next step, not the last one
    threads_.emplace_back(&WorkerPool::loop, this, int(threads_.size()) + 1, generation_.load(std::memory_order_acquire));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    workers_ = workers;
    pending_.store(int(threads_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  f(0);
  while (pending_.load(std::memory_order_acquire) > 0) std::this_thread::yield();
}

void WorkerPool::loop(int index, std::uint64_t seen) {
  for (;;) {
    const auto spin_until = std::chrono::steady_clock::now() + kSpin;
    while (generation_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < spin_until) {
    }
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop_) return;
    const std::function<void(int)>* job = job_;
    const bool works = index < workers_;
    lock.unlock();
    if (works) (*job)(index);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace pcphong
