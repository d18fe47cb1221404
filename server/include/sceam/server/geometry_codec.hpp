#pragma once

// JSON shapes of core's geometry: poses as {x, y, theta}, polygons as GeoJSON (RFC 7946:
// rings closed, outer rings counter-clockwise, holes clockwise, coordinates in metres of
// the map frame rather than WGS84, as GeoJSON's "prior arrangement" clause allows).

#include <vector>

#include <nlohmann/json.hpp>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

nlohmann::json EncodePose(const Pose2& pose);
// {x, y, theta}, all required, no other keys.
Pose2 DecodePose(const JsonReader& reader);

nlohmann::json EncodePoint(const Point2& point);      // [x, y]
nlohmann::json EncodeBounds(const BoundingBox& box);  // {min: [x, y], max: [x, y]}

// A GeoJSON MultiPolygon geometry.
nlohmann::json EncodeMultiPolygon(const MultiPolygon& polygons);
// Round-trips EncodeMultiPolygon; used for the journal, not for requests (those go through
// core's ParseFloorPlanJson, which validates).
MultiPolygon DecodeMultiPolygon(const nlohmann::json& geometry);

}  // namespace sceam::server
