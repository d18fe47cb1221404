#pragma once

// Checks a scan from outside before it reaches the mapper. The limits are the service's
// size bounds; readings outside [range_min, range_max] are not errors (they are
// no-returns, as in ROS).

#include <cstddef>
#include <variant>

#include "sceam/common/result.hpp"
#include "sceam/scan/laser_scan.hpp"

namespace sceam {

struct ScanLimits {
  std::size_t max_beams = 10'000;
  double max_range_m = 100.0;
  double max_pose_distance_m = 10'000.0;  // from the map origin
};

using Valid = std::monostate;

// Names the first offending field: "ranges", "angle_increment", "range_max", "pose", ...
Result<Valid> ValidateScan(const LaserScan& scan, const ScanLimits& limits);
Result<Valid> ValidatePose(const Pose2& pose, const ScanLimits& limits, const char* field);
Result<Valid> ValidateScan(const OdometryScan& input, const ScanLimits& limits);

}  // namespace sceam
