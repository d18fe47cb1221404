#include "sceam/scan/scan_validation.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace sceam {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

InputError Error(const char* field, std::string message) { return {field, std::move(message)}; }

}  // namespace

Result<Valid> ValidateScan(const LaserScan& scan, const ScanLimits& limits) {
  const std::size_t n = scan.ranges.size();
  if (n == 0) return Error("ranges", "must have at least one beam");
  if (n > limits.max_beams) {
    return Error("ranges", std::to_string(n) + " beams, more than the limit of " +
                               std::to_string(limits.max_beams));
  }
  if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(scan.angle_max_rad)) {
    return Error("angle_min", "angles must be finite");
  }
  if (!std::isfinite(scan.angle_increment_rad) || scan.angle_increment_rad <= 0.0) {
    return Error("angle_increment",
                 Number(scan.angle_increment_rad) + " must be finite and positive");
  }
  // ROS: angle_max is the last beam's angle. Half an increment of slack absorbs the
  // rounding of logs that print angles with few digits.
  const double expected_max = scan.BeamAngle(n - 1);
  if (std::abs(expected_max - scan.angle_max_rad) > 0.5 * scan.angle_increment_rad) {
    return Error("ranges", std::to_string(n) + " beams do not fit angle_min " +
                               Number(scan.angle_min_rad) + " to angle_max " +
                               Number(scan.angle_max_rad) + " at increment " +
                               Number(scan.angle_increment_rad));
  }
  if (expected_max - scan.angle_min_rad > 2.0 * std::numbers::pi + 1e-6) {
    return Error("angle_increment", "the beams span more than a full turn");
  }
  if (!std::isfinite(scan.range_min_m) || scan.range_min_m < 0.0) {
    return Error("range_min", Number(scan.range_min_m) + " must be finite and not negative");
  }
  if (!std::isfinite(scan.range_max_m) || scan.range_max_m <= scan.range_min_m) {
    return Error("range_max", Number(scan.range_max_m) + " must be finite and above range_min");
  }
  if (scan.range_max_m > limits.max_range_m) {
    return Error("range_max", Number(scan.range_max_m) + " m is above the limit of " +
                                  Number(limits.max_range_m) + " m");
  }
  if (!scan.intensities.empty() && scan.intensities.size() != n) {
    return Error("intensities", std::to_string(scan.intensities.size()) + " values for " +
                                    std::to_string(n) + " beams");
  }
  if (!std::isfinite(scan.stamp_s)) return Error("stamp", "must be finite");
  return Valid{};
}

Result<Valid> ValidatePose(const Pose2& pose, const ScanLimits& limits, const char* field) {
  if (!IsFinite(pose)) return Error(field, "x, y and theta must be finite");
  const double distance = std::hypot(pose.x, pose.y);
  if (distance > limits.max_pose_distance_m) {
    return Error(field, Number(distance) + " m from the origin, above the limit of " +
                            Number(limits.max_pose_distance_m) + " m");
  }
  return Valid{};
}

Result<Valid> ValidateScan(const OdometryScan& input, const ScanLimits& limits) {
  Result<Valid> scan = ValidateScan(input.scan, limits);
  if (!scan) return scan;
  return ValidatePose(input.odometry, limits, "pose");
}

}  // namespace sceam
