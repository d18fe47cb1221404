#include "sceam/simulation/differential_drive.hpp"

#include <algorithm>
#include <cmath>

namespace sceam {
namespace {

// The pose reached by driving `speed` and turning `turn_rate` for dt (exact arc).
Pose2 Integrate(const Pose2& pose, double speed, double turn_rate, double dt) {
  const double turn = turn_rate * dt;
  const double length = speed * dt;
  Pose2 increment{length, 0.0, turn};
  if (std::abs(turn) > 1e-9) {
    const double radius = length / turn;
    increment.x = radius * std::sin(turn);
    increment.y = radius * (1.0 - std::cos(turn));
  }
  return pose * increment;
}

}  // namespace

DifferentialDrive::DifferentialDrive(const World& world, const DriveOptions& options,
                                     const Pose2& start)
    : world_(world), options_(options), pose_(start), drift_(options.drift) {
  drift_.Apply(start);
}

bool DifferentialDrive::CanMove(const Point2& from, const Point2& to) const {
  const double radius = options_.body_radius_m;
  if (!world_.IsFree(to)) return false;
  const double clearance = world_.walls().Clearance(to, radius);
  // A robot already touching a wall may still back away from it.
  return clearance >= radius || clearance > world_.walls().Clearance(from, radius);
}

bool DifferentialDrive::Step(const DriveCommand& command, double dt_s) {
  const double speed =
      std::clamp(command.speed_mps, -options_.max_speed_mps, options_.max_speed_mps);
  const double turn_rate = std::clamp(command.turn_rate_rad_s, -options_.max_turn_rate_rad_s,
                                      options_.max_turn_rate_rad_s);
  const int pieces =
      std::max(1, static_cast<int>(std::ceil(std::abs(speed) * dt_s / options_.collision_step_m)));
  const double piece_s = dt_s / pieces;
  for (int i = 0; i < pieces; ++i) {
    const Pose2 next = Integrate(pose_, speed, turn_rate, piece_s);
    if (speed != 0.0 && !CanMove(pose_.Translation(), next.Translation())) {
      // Blocked: finish the turn in place, stay put.
      pose_.theta = NormalizeAngle(pose_.theta + turn_rate * piece_s * (pieces - i));
      ++bumps_;
      return false;
    }
    distance_m_ += std::abs(speed) * piece_s;
    pose_ = next;
  }
  return true;
}

Pose2 DifferentialDrive::ReadOdometry() { return drift_.Apply(pose_); }

}  // namespace sceam
