#pragma once

// JSON bodies of the responses (shapes in api/openapi.yaml) and the decoding of the one
// request body that is not core data (POST /v1/sessions).

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "sceam/server/session_config.hpp"
#include "sceam/server/session_views.hpp"

namespace sceam::server {

struct CreateSessionRequest {
  std::string name;
  SessionConfig config;
};
// {"name"?, "config"?}; an empty body creates a session with the defaults.
CreateSessionRequest DecodeCreateSession(const std::string& body, std::size_t max_grid_cells);

nlohmann::json EncodeSummary(const SessionSummary& summary);
nlohmann::json EncodeSessionDetail(const SessionSummary& summary, const SessionConfig& config);
nlohmann::json EncodeScanBatch(const ScanBatchResult& result);
nlohmann::json EncodeFloorPlanResult(const FloorPlanResult& result);
// A GeoJSON Feature: the MultiPolygon and {revision, source, area_m2, vertices}.
nlohmann::json EncodePolygonFeature(const PolygonView& view);
// nav_msgs/OccupancyGrid: {info{resolution, width, height, origin{position, orientation}},
// data[]}, plus the revision.
std::string EncodeOccupancyJson(const OccupancyView& view);
nlohmann::json EncodeTrajectory(const TrajectoryView& view);
nlohmann::json EncodeViewpoints(const ViewpointView& view);

}  // namespace sceam::server
