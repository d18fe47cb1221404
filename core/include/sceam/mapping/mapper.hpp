#pragma once

// Turns a stream of scans with odometry into maps: each scan's pose is predicted from the
// odometry increment, corrected by the scan matcher, and the scan is then inserted into
// the occupancy grid, the scan matcher's local map and (on keyframes) the polygon map,
// and appended to the trajectory. A scan is applied whole or not at all: it is validated
// and its grid growth checked before anything changes. revision() changes whenever a map
// does, so that caches of meshes and plans can be keyed by it.

#include <cstdint>
#include <optional>

#include "sceam/common/result.hpp"
#include "sceam/grid/occupancy_grid.hpp"
#include "sceam/mapping/polygon_map.hpp"
#include "sceam/mapping/trajectory.hpp"
#include "sceam/scan/laser_scan.hpp"
#include "sceam/scan/scan_validation.hpp"
#include "sceam/scan_matching/scan_matcher.hpp"

namespace sceam {

// The robot's odometry noise per step, as standard deviations: the scan matcher weighs
// its prior by it. Wider than the benchmark's drift (5 %, 2.5 %, 2 deg/m, 1 %) on purpose:
// wheel odometry on real floors is worse than that, and an overconfident prior would
// hold the match at a drifting guess.
struct OdometryNoiseOptions {
  double along_fraction = 0.1;
  double across_fraction = 0.05;
  double heading_per_m_rad = 0.05;
  double turn_fraction = 0.05;
  double min_translation_m = 0.01;  // floors, so that a standing robot can still be corrected
  double min_rotation_rad = 0.01;
};

struct MapperOptions {
  ScanLimits limits;
  ScanMatcherOptions matcher;
  OccupancyGridOptions grid;
  PolygonMapOptions polygon;
  TrajectoryOptions trajectory;
  OdometryNoiseOptions odometry_noise;
  Pose2 sensor_offset;            // the laser's pose in the robot frame
  bool use_scan_matching = true;  // off: the poses are the odometry's
};

struct ScanOutcome {
  bool applied = false;  // false for a repeated seq (an idempotent retry)
  Pose2 pose;            // the robot's corrected pose
  MatchStatus status = MatchStatus::kFirstScan;
  std::uint64_t revision = 0;
};

class Mapper {
 public:
  explicit Mapper(const MapperOptions& options = {});

  // Fails, changing nothing, on invalid input, a seq that goes backwards, or a map that
  // would exceed its cell cap.
  Result<ScanOutcome> AddScan(const LaserScan& scan, const Pose2& odometry);
  Result<ScanOutcome> AddScan(const OdometryScan& input) {
    return AddScan(input.scan, input.odometry);
  }

  const OccupancyGrid& grid() const { return grid_; }
  const Trajectory& trajectory() const { return trajectory_; }
  // See Trajectory::KeepRecentPoses; scan_count() still counts every scan.
  void KeepRecentPoses(std::size_t count) { trajectory_.KeepRecentPoses(count); }
  // Brings the polygon map up to date (lazily: keyframes are united when asked for).
  const MultiPolygon& Polygons() { return polygon_map_.Polygons(); }
  const PolygonMap& polygon_map() const { return polygon_map_; }
  const ScanMatcher& matcher() const { return matcher_; }
  const MapperOptions& options() const { return options_; }

  std::uint64_t revision() const { return revision_; }
  std::size_t scan_count() const { return trajectory_.pose_count(); }
  std::size_t rejected_matches() const { return rejected_matches_; }

 private:
  MapperOptions options_;
  OccupancyGrid grid_;
  ScanMatcher matcher_;
  PolygonMap polygon_map_;
  Trajectory trajectory_;
  std::optional<std::uint64_t> last_seq_;
  Pose2 last_odometry_;
  Pose2 last_pose_;
  MatchStatus last_status_ = MatchStatus::kFirstScan;
  std::uint64_t revision_ = 0;
  std::size_t rejected_matches_ = 0;
  std::vector<Point2> points_;  // reused buffer
};

}  // namespace sceam
