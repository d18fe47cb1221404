#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"

namespace sceam {

// A room box a plan's author drew (HouseExpo `room_category`); used for scoring only.
struct RoomAnnotation {
  std::string category;
  BoundingBox box;
};

struct FloorPlan {
  MultiPolygon regions;  // validated, outer rings CCW and holes CW
  std::vector<RoomAnnotation> rooms;
};

// Reads `{"outer": [[x,y],...], "holes": [[[x,y],...],...]}`, GeoJSON Polygon,
// MultiPolygon or a Feature holding one, and HouseExpo JSON (`verts`, `room_category`).
// Coordinates are metres. Rejects what ValidatePolygons rejects, naming the field.
Result<FloorPlan> ParseFloorPlanJson(std::string_view text);

}  // namespace sceam
