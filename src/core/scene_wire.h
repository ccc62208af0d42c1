// A Scene, View and RenderOptions as JSON with binary arrays, and back, bit for bit: what an
// isolated renderer's worker receives (cli/isolated_renderer.h). Vertex arrays travel as bytes
// (nlohmann::json::binary, CBOR byte strings), numbers as CBOR floats of their own width.
#pragma once
#include <nlohmann/json.hpp>

#include "core/renderer.h"
#include "core/scene.h"
#include "core/view.h"

namespace pcphong {

nlohmann::json scene_to_json(const Scene& scene);
// Throws std::runtime_error for a message that is not a scene_to_json's.
Scene scene_from_json(const nlohmann::json& j);

nlohmann::json view_to_json(const View& view);
View view_from_json(const nlohmann::json& j);

// Every setting but span_stats, which points into the caller's memory and cannot cross.
nlohmann::json options_to_json(const RenderOptions& options);
RenderOptions options_from_json(const nlohmann::json& j);

}  // namespace pcphong
