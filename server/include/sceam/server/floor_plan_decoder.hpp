#pragma once

#include <string>

#include "sceam/geometry/polygon.hpp"
#include "sceam/server/request_body.hpp"

namespace sceam::server {

struct FloorPlanUpload {
  MultiPolygon regions;
  std::string format;  // "polygon" (outer/holes, GeoJSON, HouseExpo) or "raster"
};

// The body of PUT .../floorplan in any accepted form:
//  - application/json with a polygon plan: {outer, holes}, GeoJSON (Polygon, MultiPolygon,
//    Feature) or HouseExpo JSON, read by core's ParseFloorPlanJson;
//  - application/json with a raster map: {"image_base64": PGM or PNG, "resolution",
//    "origin": [x, y, yaw], "negate", "occupied_thresh", "free_thresh", "mode"}: the
//    map_server YAML's fields as JSON keys ("image", the YAML's file name, is ignored);
//  - multipart/form-data with parts "image" (PGM or PNG) and "yaml" (map_server YAML).
// Throws ApiError: 400 for unreadable bodies, 415 for other media types, 422 naming the
// field for plans core refuses.
FloorPlanUpload DecodeFloorPlan(const RequestBody& body);

// The checks DecodeFloorPlan adds to core's (a plan within 10 km of the origin and 100 km
// of boundary, holes inside their outer ring), for plans that arrive another way (a
// session import's floor-plan line); fields are named under `field_prefix`.
void CheckFloorPlanRegions(const MultiPolygon& regions, const std::string& field_prefix);

}  // namespace sceam::server
