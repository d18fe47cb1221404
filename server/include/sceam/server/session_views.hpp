#pragma once

// What a session answers with: values copied out under the session's lock, so that
// encoding them for a response does not hold it.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/grid/map_server_export.hpp"
#include "sceam/mapping/trajectory.hpp"
#include "sceam/scan_matching/match_status.hpp"

namespace sceam::server {

struct SessionInfo {
  std::string id;
  std::string name;
  std::string created_at;  // RFC 3339, UTC
};

// Where the session's polygon map comes from.
enum class MapSource { kNone, kFloorPlan, kScans };
const char* ToString(MapSource source);

struct SessionSummary {
  SessionInfo info;
  std::uint64_t revision = 0;
  std::size_t scan_count = 0;
  std::size_t rejected_matches = 0;
  double free_area_m2 = 0.0;  // of the grid once scans arrived, else of the floor plan
  double trajectory_length_m = 0.0;
  std::optional<Pose2> pose;  // the last corrected pose
  std::optional<std::uint64_t> last_seq;
  MapSource map_source = MapSource::kNone;
  bool has_floor_plan = false;
};

struct ScanAck {
  std::uint64_t seq = 0;
  Pose2 pose;
  MatchStatus status = MatchStatus::kFirstScan;
  std::uint64_t revision = 0;  // the session's revision right after this scan
  bool duplicate = false;      // an idempotent retry: acknowledged again, not applied
};

struct ScanBatchResult {
  std::vector<ScanAck> scans;
  std::size_t applied = 0;
  std::uint64_t revision = 0;
};

struct FloorPlanResult {
  std::uint64_t revision = 0;
  std::string format;
  std::size_t regions = 0;
  std::size_t vertices = 0;
  double area_m2 = 0.0;
  BoundingBox bounds;
};

struct PolygonView {
  std::uint64_t revision = 0;
  MapSource source = MapSource::kNone;
  std::shared_ptr<const MultiPolygon> polygons;
};

// nav_msgs/OccupancyGrid: row-major from the lower-left cell, -1 unknown, else 0..100.
struct OccupancyView {
  std::uint64_t revision = 0;
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;
  Point2 origin;  // map-frame corner of the lower-left cell
  std::vector<std::int8_t> data;
};

struct MapServerView {
  std::uint64_t revision = 0;
  MapServerFiles files;
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;
  Point2 origin;
};

struct TrajectoryView {
  std::uint64_t revision = 0;
  std::vector<std::uint64_t> seqs;  // one per pose
  std::vector<TrajectoryPose> poses;
  std::vector<Point2> nodes;
  double length_m = 0.0;
};

// iSCEAM's layers over the visibility mesh of one revision.
struct MeshLayers {
  std::uint64_t revision = 0;
  std::optional<Mesh> informative;  // none when the grid has no uncertain cell
  Mesh combined;
};

struct MeshLayerView {
  std::uint64_t revision = 0;
  std::shared_ptr<const Mesh> mesh;
};

struct GoalResultView {
  std::uint64_t goal_id = 0;
  std::string outcome;
  bool known = false;  // the last plan issued it (else it was taken by its position)
  std::uint64_t revision = 0;
  std::size_t failed_goals = 0;
  std::size_t reached_goals = 0;
};

struct UnvisitedView {
  std::uint64_t revision = 0;
  std::string strategy;
  std::vector<Point2> candidates;
  std::vector<Point2> remaining;
  double search_radius_m = 0.0;
  bool done = false;
  std::string status;
  std::optional<std::uint64_t> plan_id;  // the plan it was taken from, when one
};

struct ViewpointView {
  std::uint64_t revision = 0;
  MapSource source = MapSource::kNone;
  std::shared_ptr<const ViewpointResult> result;
  double compute_ms = 0.0;  // what computing it took (once per revision)
};

}  // namespace sceam::server
