#pragma once

#include <optional>
#include <string>

#include "sceam/common/result.hpp"
#include "sceam/io/floor_plan_json.hpp"

namespace sceam::sim {

// A bare image's free threshold: occupancy (255 - grey) / 255 below it, so grey >= 250.
inline constexpr double kBareImageFreeThresh = 5.5 / 255.0;

// Reads a floor plan file of any format core parses: JSON (outer/holes, GeoJSON,
// HouseExpo), a map_server YAML naming its image, or a bare PGM/PNG, which needs
// `resolution_m` (its origin is then (0, 0) at the lower-left corner, and only grey >= 250
// is free).
Result<FloorPlan> LoadFloorPlan(const std::string& path, std::optional<double> resolution_m);

// Whole file as bytes; an InputError naming the path when it cannot be read.
Result<std::string> ReadFile(const std::string& path);

}  // namespace sceam::sim
