#pragma once

// The simulated robot's body: a disc on a differential drive. Commands are clamped to the
// speed and turn-rate limits and integrated exactly along the arc; a motion that would
// bring the disc into a wall is not taken (a bumper stop: the robot turns in place but
// does not move), so a robot that trusts a wrong map stalls rather than passing through
// walls. The drive also keeps the wheel odometry, drifted by the mapping layer's seeded
// model, which is what the robot reports with each scan.

#include "sceam/geometry/pose2.hpp"
#include "sceam/mapping/odometry_drift.hpp"
#include "sceam/simulation/world.hpp"

namespace sceam {

struct DriveOptions {
  double max_speed_mps = 0.5;
  double max_turn_rate_rad_s = 1.0;
  double body_radius_m = 0.2;
  // Longest straight piece checked against the walls at once, shorter than any wall.
  double collision_step_m = 0.05;
  OdometryDriftOptions drift;
};

struct DriveCommand {
  double speed_mps = 0.0;
  double turn_rate_rad_s = 0.0;
};

class DifferentialDrive {
 public:
  DifferentialDrive(const World& world, const DriveOptions& options, const Pose2& start);

  // Moves for dt_s under the (clamped) command. Returns false when a wall stopped it.
  bool Step(const DriveCommand& command, double dt_s);
  // The drifted odometry pose at the current true pose; call once per reported scan, as
  // the drift model draws noise per increment.
  Pose2 ReadOdometry();

  const Pose2& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }
  int bumps() const { return bumps_; }
  const DriveOptions& options() const { return options_; }

 private:
  bool CanMove(const Point2& from, const Point2& to) const;

  const World& world_;
  DriveOptions options_;
  Pose2 pose_;
  OdometryDrift drift_;
  double distance_m_ = 0.0;
  int bumps_ = 0;
};

}  // namespace sceam
