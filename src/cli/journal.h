// conform's journal, DIR/journal.jsonl: the run's settings, then each case's and each job's result
// as it finishes, one JSON line each, appended and flushed to disk (fsync) before the next case
// starts, its images already in place. `conform --resume DIR` reads it after a SIGKILL, a power cut
// or a Ctrl-C, skips what it holds, and ends with what an uninterrupted run writes (docs/runner.md).
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace pcphong::cli {

class Journal {
 public:
  Journal() = default;
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  Journal(Journal&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Journal& operator=(Journal&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }

  // A new journal holding `header` (any old one is replaced).
  static Journal begin(const std::filesystem::path& path, const nlohmann::json& header);
  // An existing journal, opened for appending: its header and entries. A last line cut short (the
  // power failed as it was written) is dropped, and its case runs again. Throws std::runtime_error
  // naming the file when there is no journal or its header is not one.
  static Journal resume(const std::filesystem::path& path, nlohmann::json& header, std::vector<nlohmann::json>& entries);

  // One line, on disk when this returns.
  void append(const nlohmann::json& entry);

 private:
  explicit Journal(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace pcphong::cli
