#include "core/frame_memory.h"

#include <sys/mman.h>
#include <unistd.h>

#include <map>
#include <mutex>

namespace pcphong {
namespace {

// The blocks in use, and this process's own blocks that arrays let go, kept for the next arrays
// (kPooledBlocks of them, kPooledBytes, at most): a frame drawn and dropped render after render (Renderer::render)
// takes the same blocks again, whose pages are in place in this process and in the worker that
// adopted them. A fresh block's pages fault in on both sides, at about 10 us a page on this VM
// (docs/runner.md).
constexpr std::size_t kPooledBlocks = 16, kPooledBytes = std::size_t(256) << 20;
struct Entry {
  SharedBlock block;
  bool own = false;  // made here, not adopted from another process's file
};
struct Registry {
  std::mutex mutex;
  std::map<const void*, Entry> blocks;
  std::vector<std::pair<void*, SharedBlock>> pool;  // oldest first
  std::uint64_t next_id = 1;
};
Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: arrays may outlive static destruction
  return *r;
}

thread_local bool share_allocations = false;
thread_local int adopt_fd = -1;
thread_local std::size_t adopt_bytes = 0;

std::size_t page_rounded(std::size_t bytes) {
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  return (std::max<std::size_t>(bytes, 1) + page - 1) / page * page;
}

// Maps `fd` (sized `bytes`) and records the block; closes fd and throws if it cannot.
void* map_block(int fd, std::size_t bytes, bool own) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) {
    close(fd);
    throw std::bad_alloc();
  }
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.blocks[p] = Entry{SharedBlock{fd, bytes, r.next_id++}, own};
  return p;
}

void unmap(void* p, const SharedBlock& b) {
  munmap(p, b.bytes);
  close(b.fd);
}

// The smallest pooled block of at least `bytes`, taken out of the pool, or null.
void* from_pool(std::size_t bytes) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto best = r.pool.end();
  for (auto it = r.pool.begin(); it != r.pool.end(); ++it)
    if (it->second.bytes >= bytes && (best == r.pool.end() || it->second.bytes < best->second.bytes)) best = it;
  if (best == r.pool.end()) return nullptr;
  void* p = best->first;
  r.blocks[p] = Entry{best->second, true};
  r.pool.erase(best);
  return p;
}

}  // namespace

std::optional<SharedBlock> shared_block_at(const void* data) {
  if (!data) return std::nullopt;
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.blocks.find(data);
  if (it == r.blocks.end()) return std::nullopt;
  return it->second.block;
}

ShareFrameAllocations::ShareFrameAllocations() : was_(share_allocations) { share_allocations = true; }
ShareFrameAllocations::~ShareFrameAllocations() { share_allocations = was_; }

AdoptSharedFile::AdoptSharedFile(int fd, std::size_t bytes) { adopt_fd = fd, adopt_bytes = bytes; }
AdoptSharedFile::~AdoptSharedFile() {
  if (adopt_fd >= 0) close(adopt_fd);
  adopt_fd = -1, adopt_bytes = 0;
}

void* allocate_frame_memory(std::size_t bytes) {
  if (adopt_fd >= 0 && bytes <= adopt_bytes) {
    const int fd = adopt_fd;
    adopt_fd = -1;
    return map_block(fd, adopt_bytes, false);
  }
  if (!share_allocations) return ::operator new(bytes);
  if (void* pooled = from_pool(bytes)) return pooled;
  const std::size_t size = page_rounded(bytes);
  const int fd = memfd_create("pcphong-frame-array", MFD_CLOEXEC);
  if (fd < 0) throw std::bad_alloc();
  if (ftruncate(fd, off_t(size)) != 0) {
    close(fd);
    throw std::bad_alloc();
  }
  return map_block(fd, size, true);
}

void free_frame_memory(void* p, std::size_t) {
  if (!p) return;
  {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    if (const auto it = r.blocks.find(p); it != r.blocks.end()) {
      const Entry e = it->second;
      r.blocks.erase(it);
      if (!e.own) return unmap(p, e.block);
      r.pool.emplace_back(p, e.block);
      std::size_t pooled = 0;
      for (const auto& [q, b] : r.pool) pooled += b.bytes;
      while (r.pool.size() > kPooledBlocks || pooled > kPooledBytes) {
        pooled -= r.pool.front().second.bytes;
        unmap(r.pool.front().first, r.pool.front().second);
        r.pool.erase(r.pool.begin());
      }
      return;
    }
  }
  ::operator delete(p);
}

}  // namespace pcphong
