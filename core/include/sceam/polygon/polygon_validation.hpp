#pragma once

#include <optional>
#include <string>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"

namespace sceam {

inline constexpr std::size_t kMaxPlanVertices = 100'000;

// Checks what a floor plan must be before anything is computed on it: every ring has at
// least 3 distinct finite vertices, no ring crosses itself, no part has zero area, at
// most kMaxPlanVertices in all. `field` prefixes the error's field ("outer", "holes[2]").
// Rings may be given closed or open; consecutive duplicates are tolerated.
std::optional<InputError> ValidatePolygons(const MultiPolygon& polygons, const std::string& field);

}  // namespace sceam
