// A frame's way back from an isolated renderer's worker (cli/isolated_renderer.cpp): pcphong sizes
// the caller's frame arrays in shared blocks (core/frame_memory.h) and passes their files with each
// request; the worker's frame adopts them, so that the renderer draws straight into pcphong's
// memory, with no copy beyond the in-process path's (docs/runner.md, "Frames"). An array the worker
// could not draw in place (its renderer let the block go, or none was offered) comes back in the
// reply instead, a copy, named in the frame's metadata ("frame_copied").
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "core/renderer.h"
#include "core/view.h"

namespace pcphong::cli {

// pcphong's side: the arrays a render with `options` fills, sized for the view in shared blocks;
// the blocks in `offer` (for the request) and their files in `fds` (to pass with it).
void offer_frame(Image& frame, const View& view, const RenderOptions& options, nlohmann::json& offer, std::vector<int>& fds);

// The worker's side: for each array, the parent's block it holds and where that lies here. An array
// already in its block stays, so that a frame drawn again does not map (and fault in) its pages
// again.
struct Adopted {
  std::uint64_t id = 0;
  const void* at = nullptr;
};
using AdoptedArrays = std::map<std::string, Adopted>;

// The worker's frame arrays in the offered blocks; every file in `fds` is used or closed.
void adopt_frame(Image& frame, const nlohmann::json& offer, std::vector<int>& fds, AdoptedArrays& adopted);

// The worker's reply: the frame's size, format and metadata, each array's byte size, and the bytes
// of any not in its block.
std::vector<std::uint8_t> reply_frame(Image& frame, const AdoptedArrays& adopted);

// pcphong's side: the reply into `frame`, whose offered arrays the worker drew in place.
void take_frame(const std::vector<std::uint8_t>& payload, const nlohmann::json& offer, Image& frame);

}  // namespace pcphong::cli
