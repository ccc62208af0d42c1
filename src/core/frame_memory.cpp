#include "core/frame_memory.h"

#include <sys/mman.h>
#include <unistd.h>

#include <map>
#include <mutex>

namespace pcphong {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<const void*, SharedBlock> blocks;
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
void* map_block(int fd, std::size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) {
    close(fd);
    throw std::bad_alloc();
  }
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.blocks[p] = SharedBlock{fd, bytes, r.next_id++};
  return p;
}

}  // namespace

std::optional<SharedBlock> shared_block_at(const void* data) {
  if (!data) return std::nullopt;
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.blocks.find(data);
  if (it == r.blocks.end()) return std::nullopt;
  return it->second;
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
    return map_block(fd, adopt_bytes);
  }
  if (!share_allocations) return ::operator new(bytes);
  const std::size_t size = page_rounded(bytes);
  const int fd = memfd_create("pcphong-frame-array", MFD_CLOEXEC);
  if (fd < 0) throw std::bad_alloc();
  if (ftruncate(fd, off_t(size)) != 0) {
    close(fd);
    throw std::bad_alloc();
  }
  return map_block(fd, size);
}

void free_frame_memory(void* p, std::size_t bytes) {
  if (!p) return;
  {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    if (const auto it = r.blocks.find(p); it != r.blocks.end()) {
      munmap(p, it->second.bytes);
      close(it->second.fd);
      r.blocks.erase(it);
      return;
    }
  }
  ::operator delete(p, bytes);
}

}  // namespace pcphong
