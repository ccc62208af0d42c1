// The stability sweep's table and JSON (`pcphong stability`, `pcphong conform`).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/stability.h"

namespace pcphong {

std::string stability_markdown_header();
std::string stability_markdown_row(const StabilityResult& r);
nlohmann::json stability_json(const StabilityCase& c, const StabilityResult& r);

}  // namespace pcphong
