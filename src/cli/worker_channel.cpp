#include "cli/worker_channel.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace pcphong::cli {

using Clock = std::chrono::steady_clock;

namespace {

bool send_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = send(fd, p, n, MSG_NOSIGNAL);  // a dead peer is EPIPE, not SIGPIPE
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k, n -= std::size_t(k);
  }
  return true;
}

}  // namespace

// The header goes with `fds` attached (SCM_RIGHTS): the files a frame's arrays live in.
bool send_message(int fd, Message kind, const std::vector<std::uint8_t>& payload, const std::vector<int>& fds) {
  Header h{std::uint32_t(kind), 0, payload.size()};
  if (!fds.empty()) {
    iovec io{&h, sizeof h};
    std::vector<char> control(CMSG_SPACE(sizeof(int) * fds.size()), 0);
    msghdr msg{};
    msg.msg_iov = &io, msg.msg_iovlen = 1;
    msg.msg_control = control.data(), msg.msg_controllen = control.size();
    cmsghdr* c = CMSG_FIRSTHDR(&msg);
    c->cmsg_level = SOL_SOCKET, c->cmsg_type = SCM_RIGHTS, c->cmsg_len = CMSG_LEN(sizeof(int) * fds.size());
    std::memcpy(CMSG_DATA(c), fds.data(), sizeof(int) * fds.size());
    ssize_t k;
    do k = sendmsg(fd, &msg, MSG_NOSIGNAL);
    while (k < 0 && errno == EINTR);
    if (k <= 0) return false;
    if (std::size_t(k) < sizeof h && !send_all(fd, reinterpret_cast<char*>(&h) + k, sizeof h - std::size_t(k))) return false;
    return send_all(fd, payload.data(), payload.size());
  }
  return send_all(fd, &h, sizeof h) && send_all(fd, payload.data(), payload.size());
}

bool send_text(int fd, Message kind, const std::string& text) {
  return send_message(fd, kind, std::vector<std::uint8_t>(text.begin(), text.end()));
}

// Reads n bytes, waiting until `deadline` if there is one.
namespace {

// Files passed with the data (SCM_RIGHTS) are appended to `fds`, where it is given.
Read read_all(int fd, void* data, std::size_t n, std::optional<Clock::time_point> deadline, std::vector<int>* fds = nullptr) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return Read::Timeout;
      pollfd pfd{fd, POLLIN, 0};
      const int r = poll(&pfd, 1, int(std::min<long long>(left, 1 << 30)));
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) return Read::Timeout;
    }
    iovec io{p, n};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int) * 16)];
    msghdr msg{};
    msg.msg_iov = &io, msg.msg_iovlen = 1;
    msg.msg_control = control, msg.msg_controllen = sizeof control;
    const ssize_t k = recvmsg(fd, &msg, MSG_CMSG_CLOEXEC);
    if (k < 0 && errno == EINTR) continue;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS)
        for (std::size_t i = 0; i < (c->cmsg_len - CMSG_LEN(0)) / sizeof(int); ++i) {
          int passed;
          std::memcpy(&passed, CMSG_DATA(c) + i * sizeof(int), sizeof(int));
          if (fds) fds->push_back(passed);
          else close(passed);
        }
    if (k <= 0) return Read::Closed;
    p += k, n -= std::size_t(k);
  }
  return Read::Ok;
}

}  // namespace

Read read_message(int fd, Header& h, std::vector<std::uint8_t>& payload, std::optional<Clock::time_point> deadline,
                  std::vector<int>* fds) {
  if (Read r = read_all(fd, &h, sizeof h, deadline, fds); r != Read::Ok) return r;
  if (h.size > (std::uint64_t(1) << 36)) return Read::Closed;  // not a message of ours
  payload.resize(h.size);
  return read_all(fd, payload.data(), payload.size(), deadline);
}

}  // namespace pcphong::cli
