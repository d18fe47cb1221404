#pragma once

// A 2D laser scan in the shape of ROS sensor_msgs/LaserScan. Beam i points at
// angle_min_rad + i * angle_increment_rad in the sensor frame (x forward, CCW positive).
//
// No-return encoding: a beam whose range is NaN, infinite, or outside
// [range_min_m, range_max_m] carries no return (ROS semantics; JSON's null arrives as NaN).
// A plain float vector keeps a 360-beam scan in 1.4 kB and the hot loops branch-light.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"

namespace sceam {

inline constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();

struct LaserScan {
  std::uint64_t seq = 0;
  double stamp_s = 0.0;
  double angle_min_rad = 0.0;
  double angle_max_rad = 0.0;  // angle of the last beam, as in ROS
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges;
  std::vector<float> intensities;  // empty or one per beam

  double BeamAngle(std::size_t i) const {
    return angle_min_rad + static_cast<double>(i) * angle_increment_rad;
  }
  bool IsReturn(float range) const {
    return std::isfinite(range) && range >= range_min_m && range <= range_max_m;
  }
};

// A scan and the odometry pose of the robot at its stamp.
struct OdometryScan {
  LaserScan scan;
  Pose2 odometry;
};

// Returns of the scan in the sensor frame, in beam order, skipping beams farther than
// max_range_m (pass infinity to keep all).
std::vector<Point2> ScanPoints(const LaserScan& scan,
                               double max_range_m = std::numeric_limits<double>::infinity());

}  // namespace sceam
