#include "sceam/mapping/odometry_drift.hpp"

#include <cmath>

namespace sceam {

OdometryDrift::OdometryDrift(const OdometryDriftOptions& options)
    : options_(options), gaussian_(options.seed) {}

Pose2 OdometryDrift::Apply(const Pose2& odometry) {
  if (!started_) {
    started_ = true;
    last_true_ = last_drifted_ = odometry;
    return odometry;
  }
  Pose2 step = Between(last_true_, odometry);
  const double length = std::hypot(step.x, step.y);
  // Always draw three samples, so that one step's noise never shifts the next step's.
  const double along = gaussian_.Sample(options_.along_fraction * length);
  const double across = gaussian_.Sample(options_.across_fraction * length);
  const double heading = gaussian_.Sample(options_.heading_per_m_rad * length +
                                          options_.turn_fraction * std::abs(step.theta));
  if (length > 0.0) {
    const double ux = step.x / length, uy = step.y / length;
    step.x += ux * along - uy * across;
    step.y += uy * along + ux * across;
  }
  step.theta = NormalizeAngle(step.theta + heading);
  last_true_ = odometry;
  last_drifted_ = last_drifted_ * step;
  return last_drifted_;
}

}  // namespace sceam
