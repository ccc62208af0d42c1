#include "cli/isolated_renderer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/renderer_registry.h"
#include "core/scene_wire.h"
#include "cli/worker_channel.h"
#include "cli/worker_frame.h"

extern char** environ;

namespace pcphong::cli {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The worker's descriptor of its request socket.
constexpr int kChannelFd = 3;
// Lines of the worker's output kept for a failure's message.
constexpr std::size_t kTailLines = 4;

// ---- the worker's process ---------------------------------------------------------------------

// A hash of everything scene_to_json encodes, read in place: equal scenes have equal fingerprints,
// and a scene that changed (another scene at the same address, an edited light) a new one.
template <class T>
std::size_t hash_bytes(const std::vector<T>& v) {
  return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)));
}

std::uint64_t scene_fingerprint(const Scene& s) {
  std::uint64_t h = std::hash<std::string>{}(s.name);
  auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 0x100000001b3ull + (h >> 29); };
  for (const Mesh& m : s.meshes) {
    mix(hash_bytes(m.positions)), mix(hash_bytes(m.normals)), mix(hash_bytes(m.indices));
    mix(std::uint64_t(m.material)), mix(std::hash<std::string>{}(m.name));
    mix(hash_bytes(m.texcoords[0])), mix(hash_bytes(m.texcoords[1])), mix(hash_bytes(m.colors));
  }
  for (const TextureImage& image : s.images)
    for (const MipLevel& l : image.levels) mix(hash_bytes(l.rgba)), mix(std::uint64_t(l.width) << 32 | std::uint64_t(l.height));
  // The small parts, through their encoding.
  Scene rest;
  rest.instances = s.instances, rest.materials = s.materials, rest.lights = s.lights, rest.cameras = s.cameras;
  rest.textures = s.textures;
  rest.warnings = s.warnings;
  mix(std::hash<std::string>{}(scene_to_json(rest).dump()));
  mix(s.meshes.size());
  return h;
}

int cloexec_above(int fd) {
  const int high = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  if (high < 0) throw RenderError(std::string("worker: cannot duplicate a descriptor: ") + std::strerror(errno));
  return high;
}

std::string signal_text(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev + " (" + strsignal(sig) + ")" : "signal " + std::to_string(sig);
}

class IsolatedRenderer final : public Renderer {
 public:
  IsolatedRenderer(std::string renderer, const Isolation& isolation) : renderer_(std::move(renderer)), iso_(isolation) {
    start();
  }
  ~IsolatedRenderer() override { stop(); }
  IsolatedRenderer(const IsolatedRenderer&) = delete;
  IsolatedRenderer& operator=(const IsolatedRenderer&) = delete;

  std::string name() const override { return name_; }

  void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) override {
    if (options.span_stats)
      throw RenderError(renderer_ + ": span statistics are the in-process CPU renderer's own (--no-isolate)");
    if (pid_ < 0) start();
    json request = {{"view", view_to_json(view)}, {"options", options_to_json(options)}};
    std::vector<int> fds;
    offer_frame(frame, view, options, request["frame"], fds);
    // The scene crosses once while it stays the same (conform draws each one for every model, bench
    // frame after frame): encoding it for every render cost a copy of its arrays, and on this VM
    // their fresh pages' faults, each time.
    const std::uint64_t fingerprint = scene_fingerprint(scene);
    const bool same = sent_scene_ && fingerprint == fingerprint_;
    request["scene"] = same ? json(nullptr) : json::binary(json::to_cbor(scene_to_json(scene)));
    if (!send_message(channel_, Message::Render, json::to_cbor(request), fds)) died("while sending the scene");
    sent_scene_ = true, fingerprint_ = fingerprint;
    std::vector<std::uint8_t> payload;
    const Message reply = await_reply(payload, "no frame", "while rendering");
    if (reply == Message::Error) {
      sent_scene_ = false;  // the worker may not hold the scene (its message failed to decode): resent next time
      throw RenderError(std::string(payload.begin(), payload.end()));
    }
    if (reply == Message::OutOfMemory) {
      const std::string what(payload.begin(), payload.end());
      stop();
      throw WorkerFailure(WorkerFailureKind::Resource, renderer_ + ": out of memory" + limit_text() + ": " + what);
    }
    take_frame(payload, request["frame"], frame);
  }

  // Closes the socket (the worker ends on EOF, within half a second), else kills its process group.
  void stop() {
    if (pid_ < 0) return;
    close(channel_);
    channel_ = -1;
    bool reaped = false;
    for (int i = 0; i < 50 && !reaped; ++i) {
      reaped = waitpid(pid_, nullptr, WNOHANG) == pid_;
      if (!reaped) usleep(10000);
    }
    if (!reaped) {
      kill(-pid_, SIGKILL);  // before the reap, while its group's id is still its own
      waitpid(pid_, nullptr, 0);
    }
    close_files();
  }

 private:
  std::optional<Clock::time_point> deadline() const {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(iso_.timeout_seconds));
  }

  std::string limit_text() const {
    return iso_.memory_limit_bytes ? " under --memory-limit " + std::to_string(iso_.memory_limit_bytes >> 20) + " MiB" : "";
  }

  void start() {
    int pair[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0)
      throw RenderError(renderer_ + ": cannot create the worker's socket: " + std::strerror(errno));
    channel_ = cloexec_above(pair[0]);
    const int child_channel = cloexec_above(pair[1]);
    log_ = cloexec_above(memfd_create("pcphong-worker-output", MFD_CLOEXEC));
    // The worker appends, so that truncating the log between renders restarts it at 0.
    const int log_append = cloexec_above(open(("/proc/self/fd/" + std::to_string(log_)).c_str(), O_WRONLY | O_APPEND));

    char exe[4096];
    if (!iso_.worker_executable.empty()) {
      std::snprintf(exe, sizeof exe, "%s", iso_.worker_executable.c_str());
    } else {
      const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
      if (n <= 0) throw RenderError(renderer_ + ": cannot find pcphong's executable for the worker");
      exe[n] = 0;
    }
    const std::string limit = std::to_string(iso_.memory_limit_bytes);
    std::vector<std::string> args = {exe, kWorkerCommand, renderer_, limit};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&files, log_append, 1);
    posix_spawn_file_actions_adddup2(&files, log_append, 2);
    posix_spawn_file_actions_adddup2(&files, child_channel, kChannelFd);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    // Its own process group: a timeout kills whatever the renderer started, and the terminal's
    // Ctrl-C reaches pcphong, which ends its workers.
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    const int err = posix_spawn(&pid_, exe, &files, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attr);
    close(child_channel);
    close(log_append);
    if (err != 0) {
      pid_ = -1;
      close_files();
      throw RenderError(renderer_ + ": cannot start a worker: " + std::strerror(err));
    }
    sent_scene_ = false;
    std::vector<std::uint8_t> payload;
    if (await_reply(payload, "not loaded", "while loading") != Message::Ready) {
      stop();
      throw RenderError(std::string(payload.begin(), payload.end()));
    }
    name_.assign(payload.begin(), payload.end());
  }

  // The worker's reply within --timeout, its output passed on; a timeout or a dead worker is the
  // WorkerFailure they make (`late`: what did not come; `when`: what it was doing).
  Message await_reply(std::vector<std::uint8_t>& payload, const char* late, const char* when) {
    Header h;
    const Read r = read_message(channel_, h, payload, deadline());
    forward_output();
    if (r == Read::Timeout) timed_out(late);
    if (r == Read::Closed) died(when);
    return Message(h.kind);
  }

  void close_files() {
    for (int* fd : {&channel_, &log_})
      if (*fd >= 0) close(*fd), *fd = -1;
    pid_ = -1;
    sent_scene_ = false;
  }

  [[noreturn]] void timed_out(const char* what) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    forward_output();
    const std::string message = renderer_ + ": " + what + " within --timeout " + seconds_text() + " s; worker killed" + tail_text();
    close_files();
    throw WorkerFailure(WorkerFailureKind::Timeout, message);
  }

  // The worker closed its socket: it died or exited. Its peak resident memory tells a render that
  // ran into --memory-limit (and crashed on a failed allocation) from another crash.
  [[noreturn]] void died(const char* when) {
    kill(-pid_, SIGKILL);  // whatever is left of its group
    int status = 0;
    rusage usage{};
    wait4(pid_, &status, 0, &usage);
    forward_output();
    const std::string how = WIFSIGNALED(status) ? "died of " + signal_text(WTERMSIG(status))
                                                : "exited with status " + std::to_string(WEXITSTATUS(status));
    const bool near_limit = iso_.memory_limit_bytes &&
                            std::uint64_t(usage.ru_maxrss) * 1024 >= iso_.memory_limit_bytes / 2;
    const std::string message = renderer_ + ": the worker " + how + " " + when +
                                (near_limit ? " at " + std::to_string(usage.ru_maxrss >> 10) + " MiB resident" + limit_text() : "") +
                                tail_text();
    close_files();
    throw WorkerFailure(near_limit ? WorkerFailureKind::Resource : WorkerFailureKind::Crash, message);
  }

  std::string seconds_text() const {
    char b[32];
    std::snprintf(b, sizeof b, "%g", iso_.timeout_seconds);
    return b;
  }

  std::string tail_text() const {
    std::string t;
    for (const std::string& line : tail_) t += (t.empty() ? "" : " | ") + line;
    return t.empty() ? "" : "; its last output: " + t;
  }

  // The worker's output since the last render, to pcphong's stderr as if it ran in-process; its
  // last lines are kept for a failure's message.
  void forward_output() {
    if (log_ < 0) return;
    std::string text;
    char buffer[65536];
    for (off_t at = 0;;) {
      const ssize_t k = pread(log_, buffer, sizeof buffer, at);
      if (k <= 0) break;
      text.append(buffer, std::size_t(k)), at += k;
    }
    if (ftruncate(log_, 0) != 0) return;
    if (text.empty()) return;
    if (write(2, text.data(), text.size()) < 0) {}
    tail_.clear();
    std::size_t end = text.size();
    while (end > 0 && tail_.size() < kTailLines) {
      while (end > 0 && text[end - 1] == '\n') --end;
      const std::size_t begin = text.rfind('\n', end ? end - 1 : 0);
      const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
      if (end > from) tail_.insert(tail_.begin(), text.substr(from, std::min<std::size_t>(end - from, 200)));
      if (from == 0) break;
      end = from - 1;
    }
  }

  std::string renderer_, name_;
  Isolation iso_;
  pid_t pid_ = -1;
  int channel_ = -1, log_ = -1;
  bool sent_scene_ = false;  // the worker holds the scene of `fingerprint_`
  std::uint64_t fingerprint_ = 0;
  std::vector<std::string> tail_;
};

// The worker's loop: one request, one reply, until pcphong closes the socket.
int serve(Renderer& renderer) {
  Scene scene;
  Image frame;
  AdoptedArrays adopted;
  Header h;
  std::vector<std::uint8_t> payload;
  std::vector<int> fds;
  while (read_message(kChannelFd, h, payload, std::nullopt, &fds) == Read::Ok) {
    if (Message(h.kind) != Message::Render) return 1;
    try {
      const json request = json::from_cbor(payload);
      if (!request.at("scene").is_null()) scene = scene_from_json(json::from_cbor(request.at("scene").get_binary()));
      adopt_frame(frame, request.at("frame"), fds, adopted);
      renderer.render_into(scene, view_from_json(request.at("view")), options_from_json(request.at("options")), frame);
      if (!send_message(kChannelFd, Message::Frame, reply_frame(frame, adopted))) return 1;
    } catch (const std::bad_alloc&) {
      frame = Image();
      adopted.clear();
      if (!send_text(kChannelFd, Message::OutOfMemory, "an allocation failed")) return 1;
    } catch (const std::exception& e) {
      if (!send_text(kChannelFd, Message::Error, e.what())) return 1;
    }
    for (int fd : fds)
      if (fd >= 0) close(fd);
    fds.clear();
  }
  return 0;
}

}  // namespace

const char* status_name(WorkerFailureKind kind) {
  return kind == WorkerFailureKind::Crash ? "crash" : kind == WorkerFailureKind::Timeout ? "timeout" : "resource";
}

std::unique_ptr<Renderer> make_isolated_renderer(const std::string& renderer, const Isolation& isolation) {
  return std::make_unique<IsolatedRenderer>(renderer, isolation);
}

void restart_worker(Renderer& renderer) {
  if (auto* isolated = dynamic_cast<IsolatedRenderer*>(&renderer)) isolated->stop();
}

int run_worker(int argc, char** argv) {
  if (argc != 4) return 5;
  // pcphong gone, the worker goes too, even in the middle of a render.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) return 1;
  if (const std::uint64_t limit = std::strtoull(argv[3], nullptr, 10); limit > 0) {
    const rlimit r{rlim_t(limit), rlim_t(limit)};
    setrlimit(RLIMIT_AS, &r);
  }
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = make_renderer(argv[2]);
  } catch (const std::exception& e) {
    send_text(kChannelFd, Message::Error, e.what());
    return 0;
  }
  if (!send_text(kChannelFd, Message::Ready, renderer->name())) return 1;
  return serve(*renderer);
}

}  // namespace pcphong::cli
