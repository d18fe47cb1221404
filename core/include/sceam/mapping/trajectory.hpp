#pragma once

// The corrected poses of a run, its length, and the trajectory nodes that SCEAM's memory
// uses: points along the path every node_spacing_m (tau) of travel, interpolated when a
// single step is longer than tau. A node is kept only in a cell (tau / 2 square) that has
// none yet: SCEAM asks only whether a candidate is near the path, and a route driven again
// and again must not grow the set.

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/scan_matching/match_status.hpp"

namespace sceam {

struct TrajectoryOptions {
  double node_spacing_m = 0.1;  // tau, as in the method's code
};

struct TrajectoryPose {
  double stamp_s = 0.0;
  Pose2 pose;
  MatchStatus status = MatchStatus::kFirstScan;
};

class Trajectory {
 public:
  explicit Trajectory(const TrajectoryOptions& options = {});

  void Append(double stamp_s, const Pose2& pose, MatchStatus status);

  // Keeps at least the last `count` (>= 1) poses in memory and forgets older ones, for a
  // caller that stores every pose elsewhere (the daemon's journal). It trims once twice as
  // many have gathered, so that trimming costs O(1) a pose.
  void KeepRecentPoses(std::size_t count);

  // The poses in memory: every one appended, unless KeepRecentPoses forgot the oldest.
  const std::vector<TrajectoryPose>& poses() const { return poses_; }
  std::size_t pose_count() const { return forgotten_poses_ + poses_.size(); }
  const std::vector<Point2>& nodes() const { return nodes_; }
  double LengthM() const { return length_m_; }

 private:
  void AddNode(const Point2& position);

  TrajectoryOptions options_;
  std::vector<TrajectoryPose> poses_;
  std::size_t forgotten_poses_ = 0;
  std::vector<Point2> nodes_;
  std::unordered_set<std::uint64_t> node_cells_;
  double length_m_ = 0.0;
  double to_next_node_m_ = 0.0;
};

// Root mean square of the position error of each pose against the pose of the same index,
// with no alignment (both runs are expected to start at the same pose).
double RmsPositionError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth);

}  // namespace sceam
