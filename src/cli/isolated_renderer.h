// A renderer in a worker process, so that the harness survives what it tests: a plug-in that
// crashes, hangs or allocates without bound costs its case, not the run (the conformance runners'
// crash isolation, docs/isolation.md). The worker is this executable started again as
// `pcphong __worker RENDERER MEMORY_LIMIT`; it loads the renderer (make_renderer) and draws each
// request. Requests travel over a socket as CBOR (core/scene_wire.h; the scene only when it
// changed); frames come back through a shared memory file, one memcpy on each side.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/renderer.h"

namespace pcphong::cli {

struct Isolation {
  bool isolate = false;                  // draw in a worker process
  double timeout_seconds = 60;           // a render (or the worker's start) that takes longer is killed
  std::uint64_t memory_limit_bytes = 0;  // the worker's address space (RLIMIT_AS); 0 = no limit
  std::string worker_executable;         // a pcphong executable; empty: this one (/proc/self/exe)
};

// How a worker failed: the case statuses crash, timeout and resource.
enum class WorkerFailureKind { Crash, Timeout, Resource };
const char* status_name(WorkerFailureKind kind);

// Thrown by an isolated renderer whose worker died, hung or ran out of memory. The worker is gone;
// the next render starts a fresh one. The message is one line: the renderer, what happened (the
// signal's name, the time, the limit), and the worker's last lines of output.
struct WorkerFailure : RenderError {
  WorkerFailureKind kind;
  WorkerFailure(WorkerFailureKind k, const std::string& message) : RenderError(message), kind(k) {}
};

// Starts the worker and waits for it to load `renderer` (a registered name or a plug-in's path).
// A renderer that cannot be loaded is the RenderError the worker met, as in-process.
std::unique_ptr<Renderer> make_isolated_renderer(const std::string& renderer, const Isolation& isolation);

// Ends an isolated renderer's worker, so that its next render runs in a fresh one (a retry);
// nothing for another renderer.
void restart_worker(Renderer& renderer);

// The worker's main: argv = {exe, "__worker", RENDERER, MEMORY_LIMIT}.
int run_worker(int argc, char** argv);
inline constexpr const char* kWorkerCommand = "__worker";

}  // namespace pcphong::cli
