#pragma once

// Follows a polyline the way a simple local planner does (pure pursuit, Coulter 1992): aim
// at the point lookahead_m further along the path than the robot's projection onto it,
// turn in place while that point lies far off the heading, and slow down near the end.
// Progress along the path only moves forward, and only within a short window, so that a
// path passing near its own earlier part is not short-cut.

#include <cstddef>
#include <vector>

#include "sceam/geometry/pose2.hpp"
#include "sceam/simulation/differential_drive.hpp"

namespace sceam {

struct PathFollowerOptions {
  double lookahead_m = 0.4;
  double turn_in_place_rad = 0.7;  // heading error beyond which the robot stops to turn
  double heading_gain = 2.5;       // turn rate per radian of heading error
  double slow_down_m = 0.6;        // the speed ramps down over the path's last metres
  double min_speed_mps = 0.1;
  double progress_window_m = 1.0;  // how far ahead the projection may jump per update
};

class PathFollower {
 public:
  PathFollower(const PathFollowerOptions& options, const DriveOptions& limits);

  void SetPath(std::vector<Point2> path);
  void SetLookahead(double lookahead_m) { options_.lookahead_m = lookahead_m; }
  DriveCommand Command(const Pose2& pose);

  // Path length from the robot's projection to the end.
  double RemainingM() const;
  const std::vector<Point2>& path() const { return path_; }

 private:
  void Project(const Point2& position);
  Point2 PointAt(double arc_m) const;

  PathFollowerOptions options_;
  double max_speed_mps_;
  double max_turn_rate_rad_s_;
  std::vector<Point2> path_;
  std::vector<double> arc_m_;  // arc length at each vertex
  double progress_m_ = 0.0;
};

}  // namespace sceam
