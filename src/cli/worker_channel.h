// pcphong and its worker (cli/isolated_renderer.cpp) talk over a Unix socket: a header (the
// message's kind and size), then its payload, CBOR or text; a request passes the files its frame
// lives in with its header (SCM_RIGHTS).
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcphong::cli {

enum class Message : std::uint32_t { Ready = 1, Render = 2, Frame = 3, Error = 4, OutOfMemory = 5 };
struct Header {
  std::uint32_t kind = 0, reserved = 0;
  std::uint64_t size = 0;
};

// False when the peer is gone.
bool send_message(int fd, Message kind, const std::vector<std::uint8_t>& payload, const std::vector<int>& fds = {});
bool send_text(int fd, Message kind, const std::string& text);

enum class Read { Ok, Closed, Timeout };
// A message, waiting until `deadline` if there is one; files passed with it are appended to `fds`
// where it is given, else closed.
Read read_message(int fd, Header& h, std::vector<std::uint8_t>& payload,
                  std::optional<std::chrono::steady_clock::time_point> deadline, std::vector<int>* fds = nullptr);

}  // namespace pcphong::cli
