// The memory a frame's arrays (core/image.h) live in: the heap, or, where an isolated renderer
// (cli/isolated_renderer.cpp) asks for it, a shared memory file (memfd) that its worker process
// maps and draws into, so that a frame crosses from the worker to pcphong without a copy
// (docs/runner.md, "Frames").
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <vector>

namespace pcphong {

// A block of shared memory: its file, its size in bytes, and an id unique within the process.
struct SharedBlock {
  int fd = -1;
  std::size_t bytes = 0;
  std::uint64_t id = 0;
};

// The shared block that starts at `data`, if it is one.
std::optional<SharedBlock> shared_block_at(const void* data);

// While one of these lives, this thread's frame allocations are shared blocks of their own.
class ShareFrameAllocations {
 public:
  ShareFrameAllocations();
  ~ShareFrameAllocations();
  ShareFrameAllocations(const ShareFrameAllocations&) = delete;
  ShareFrameAllocations& operator=(const ShareFrameAllocations&) = delete;

 private:
  bool was_;
};

// While one of these lives, this thread's next frame allocation of at most `bytes` bytes maps the
// shared file `fd` (another process's block) instead; `fd` is the mapping's from then on, closed
// when the array lets the memory go. A worker adopts its parent's frame arrays so.
class AdoptSharedFile {
 public:
  AdoptSharedFile(int fd, std::size_t bytes);
  ~AdoptSharedFile();  // closes the file if no allocation took it
  AdoptSharedFile(const AdoptSharedFile&) = delete;
  AdoptSharedFile& operator=(const AdoptSharedFile&) = delete;
};

void* allocate_frame_memory(std::size_t bytes);
void free_frame_memory(void* p, std::size_t bytes);

// A std::allocator that asks the functions above: the heap unless a scope above says otherwise.
// Stateless, so that every frame array can take another's storage (swap, move).
template <class T>
struct FrameAllocator {
  using value_type = T;
  FrameAllocator() = default;
  template <class U>
  FrameAllocator(const FrameAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_frame_memory(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_frame_memory(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const FrameAllocator<U>&) const noexcept { return true; }
};

template <class T>
using FrameArray = std::vector<T, FrameAllocator<T>>;

// Makes `v` n elements long, in a shared block (its contents are lost where it moves to one).
template <class T>
void share_array(FrameArray<T>& v, std::size_t n) {
  const auto block = shared_block_at(v.data());
  if (!block || block->bytes < n * sizeof(T)) {
    FrameArray<T> fresh;
    {
      ShareFrameAllocations scope;
      fresh.reserve(std::max<std::size_t>(n, 1));
    }
    v.swap(fresh);
  }
  v.resize(n);
}

}  // namespace pcphong
