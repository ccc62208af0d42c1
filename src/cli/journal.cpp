#include "cli/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/image_io.h"

namespace pcphong::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void write_line(int fd, const std::string& path, const json& entry) {
  const std::string line = entry.dump() + "\n";
  for (std::size_t at = 0; at < line.size();) {
    const ssize_t k = write(fd, line.data() + at, line.size() - at);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw std::runtime_error(path + ": cannot write the journal: " + std::strerror(errno));
    at += std::size_t(k);
  }
  if (fdatasync(fd) != 0) throw std::runtime_error(path + ": cannot flush the journal: " + std::strerror(errno));
}

// The directory's entry for a new file reaches the disk too.
void sync_directory(const fs::path& dir) {
  const int d = open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d >= 0) fsync(d), close(d);
}

}  // namespace

Journal::~Journal() {
  if (fd_ >= 0) close(fd_);
}

Journal Journal::begin(const fs::path& path, const json& header) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot create the journal: " + std::strerror(errno));
  Journal j(fd);
  write_line(fd, path.string(), header);
  sync_directory(path.parent_path());
  return j;
}

Journal Journal::resume(const fs::path& path, json& header, std::vector<json>& entries) {
  if (!fs::exists(path)) throw std::runtime_error(path.string() + ": no journal: not a conform output folder, or from before journals");
  const std::string text = read_text_file(path.string());
  std::size_t at = 0, good_end = 0;
  bool first = true;
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;  // cut short: dropped
    json line;
    try {
      line = json::parse(text.substr(at, nl - at));
    } catch (const json::exception&) {
      break;  // a torn write: it and anything after it are dropped
    }
    if (first) {
      if (!line.contains("conform_journal")) throw std::runtime_error(path.string() + ": not a conform journal");
      header = line;
      first = false;
    } else {
      entries.push_back(line);
    }
    at = good_end = nl + 1;
  }
  if (first) throw std::runtime_error(path.string() + ": the journal has no header");
  const int fd = open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0 || ftruncate(fd, off_t(good_end)) != 0)
    throw std::runtime_error(path.string() + ": cannot reopen the journal: " + std::strerror(errno));
  return Journal(fd);
}

void Journal::append(const json& entry) { write_line(fd_, "journal.jsonl", entry); }

}  // namespace pcphong::cli
