// The CPU renderer's C++ face: a Renderer over a Scene, and the same over a DrawList (a scene already
// resolved for one view: what its plug-in registration, cpu/cpu_plugin.cpp, receives). It keeps its
// buffers and worker threads from frame to frame.
#pragma once
#include <memory>
#include <vector>

#include "core/renderer.h"
#include "cpu/draw_list.h"

namespace pcphong {

// The CPU renderer's C++ face, with what the plug-in ABI does not carry (RenderOptions::span_stats);
// the registry's "cpu" (cli/renderer_registry.h) is the same renderer through the plug-in ABI.
std::unique_ptr<Renderer> make_cpu_renderer();

class CpuRenderer final : public Renderer {
 public:
  CpuRenderer();
  ~CpuRenderer() override;
  std::string name() const override { return "cpu"; }
  // The frame as the rest of pcphong reads it, coverage filled from alpha (Image::covered).
  void render_into(const Scene& scene, const View& view, const RenderOptions& options, Image& frame) override;
  // The frame as drawn: colour and depth, `covered` left empty (the plug-in lends it so).
  void render_list(const DrawList& list, const RenderOptions& options, Image& frame);
  // Each thread's share of the bands of rows, fixed from now on for frames of shares.size()
  // threads (for tests: the image does not depend on it); by default, and for another thread
  // count, the shares follow the threads' times frame by frame.
  void fix_band_shares(const std::vector<double>& shares);

 private:
  class Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace pcphong
