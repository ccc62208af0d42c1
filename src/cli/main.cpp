// pcphong: perspective-correct Phong shading after Romanyuk, Kryshchuk and Blahodyr (2012),
// checked pixel by pixel against Mesa. main() parses, runs the chosen subcommand, and is the only
// place that chooses exit codes.
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "compare/compare.h"
#include "core/renderer.h"
#include "io/image_io.h"
#include "scene/gltf_io.h"

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 pass, 1 warning, 2 failure, 3 size mismatch, 4 file, scene or GL error, 5 usage error.";

}  // namespace

int main(int argc, char** argv) {
  using namespace pcphong::cli;
  CLI::App app{"pcphong: perspective-correct Phong shading (Romanyuk, Kryshchuk, Blahodyr 2012), "
               "a CPU rasterizer checked pixel by pixel against Mesa OpenGL."};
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pcphong: " << e.what() << " (see pcphong --help)\n";
    return kExitUsage;
  }
  try {
    return run();
  } catch (const UsageError& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitUsage;
  } catch (const pcphong::SizeMismatch& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitSizeMismatch;
  } catch (const pcphong::SceneError& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitFileError;
  } catch (const pcphong::ImageFileError& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitFileError;
  } catch (const pcphong::RenderError& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitFileError;
  } catch (const std::bad_alloc&) {
    std::cerr << "pcphong: out of memory\n";
    return kExitFileError;
  } catch (const std::exception& e) {
    std::cerr << "pcphong: " << e.what() << "\n";
    return kExitFileError;
  }
}
