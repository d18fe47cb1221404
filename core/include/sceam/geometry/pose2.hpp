#pragma once

// A rigid transform of the plane, written once for the whole tree. `a * b` composes (b
// expressed in a's frame), `a * p` maps a point from a's frame into the parent frame,
// and Between(a, b) = a^-1 * b is b seen from a. Angles are radians, counter-clockwise,
// normalised to (-pi, pi] by the operations that produce them.

#include <cmath>
#include <numbers>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Wraps an angle into (-pi, pi].
inline double NormalizeAngle(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return angle_rad <= -std::numbers::pi ? angle_rad + 2.0 * std::numbers::pi : angle_rad;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Point2 Translation() const { return {x, y}; }

  Pose2 Inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, NormalizeAngle(-theta)};
  }

  friend Pose2 operator*(const Pose2& a, const Pose2& b) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, NormalizeAngle(a.theta + b.theta)};
  }

  friend Point2 operator*(const Pose2& a, const Point2& p) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {a.x + c * p.x() - s * p.y(), a.y + s * p.x() + c * p.y()};
  }
};

// b expressed in a's frame: the increment that takes a to b.
inline Pose2 Between(const Pose2& a, const Pose2& b) { return a.Inverse() * b; }

inline bool IsFinite(const Pose2& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta);
}

}  // namespace sceam
