// pcphong: perspective-correct Phong shading after Romanyuk, Kryshchuk and Blahodyr (2012),
// checked pixel by pixel against Mesa. main() parses, runs the chosen subcommand, and is the only
// place that chooses exit codes.
#include <malloc.h>

#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "cli/isolated_renderer.h"
#include "compare/compare.h"
#include "core/renderer.h"

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 pass, 1 warning, 2 failure, 3 size mismatch, 4 file, scene or GL error, 5 usage error, "
    "6 a renderer's worker crashed, 7 it timed out, 8 it ran out of memory, 9 an expected failure passed (conform).";

}  // namespace

int main(int argc, char** argv) {
  using namespace pcphong::cli;
  // A page fault costs about 10 us on this VM. glibc maps each allocation above its threshold
  // (128 KiB until a larger block is freed) afresh and trims the heap's top above 128 KiB, so
  // zlib's state for each PNG (about 270 KiB) faulted in anew: 2 s of an isolated conform's 17
  // (docs/runner.md). Kept in the heap and not trimmed, freed blocks are reused.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  // An isolated renderer's worker (cli/isolated_renderer.h): not a command for users.
  if (argc > 1 && std::string(argv[1]) == kWorkerCommand) return run_worker(argc, argv);
  CLI::App app{"pcphong: perspective-correct Phong shading (Romanyuk, Kryshchuk, Blahodyr 2012), "
               "a CPU rasterizer checked pixel by pixel against Mesa OpenGL."};
  app.name("pcphong");  // the name help and the man page show, whatever path ran it
  app.footer(kExitCodes);
  app.require_subcommand(1);
  app.set_version_flag("--version", "pcphong " PCPHONG_VERSION);
  Action run;
  register_scenes(app, run);
  register_render(app, run);
  register_compare(app, run);
  register_models(app, run);
  register_trade(app, run);
  register_stability(app, run);
  register_conform(app, run);
  register_bench(app, run);
  register_scaling(app, run);
  register_diff_runs(app, run);
  set_command_line(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A hidden option's error has no name before its colon (CLI11 names hidden options ""); its
    // message names it itself.
    std::string message = e.what();
    if (message.rfind(": ", 0) == 0) message.erase(0, 2);
    std::cerr << "pcphong: " << message << " (see pcphong --help)\n";
    return kExitUsage;
  }
  // SceneError, ImageFileError and RenderError (file, scene or GL) are all exit code 4, as is
  // anything unexpected: the message is one line either way.
  auto fail = [](const std::string& message, int code) {
    std::cerr << "pcphong: " << message << "\n";
    return code;
  };
  try {
    return run();
  } catch (const UsageError& e) {
    return fail(e.what(), kExitUsage);
  } catch (const WorkerFailure& e) {
    return fail(e.what(), e.kind == WorkerFailureKind::Crash     ? kExitCrash
                          : e.kind == WorkerFailureKind::Timeout ? kExitTimeout
                                                                 : kExitResource);
  } catch (const pcphong::SizeMismatch& e) {
    return fail(e.what(), kExitSizeMismatch);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", kExitFileError);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFileError);
  }
}
