#pragma once

// The corrected poses of a run, its length, and the trajectory nodes that SCEAM's memory
// uses: points along the path every node_spacing_m (tau) of travel, interpolated when a
// single step is longer than tau.

#include <cstddef>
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

  const std::vector<TrajectoryPose>& poses() const { return poses_; }
  const std::vector<Point2>& nodes() const { return nodes_; }
  double LengthM() const { return length_m_; }

 private:
  TrajectoryOptions options_;
  std::vector<TrajectoryPose> poses_;
  std::vector<Point2> nodes_;
  double length_m_ = 0.0;
  double to_next_node_m_ = 0.0;
};

// Root mean square of the position error of each pose against the pose of the same index,
// with no alignment (both runs are expected to start at the same pose).
double RmsPositionError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth);

}  // namespace sceam
