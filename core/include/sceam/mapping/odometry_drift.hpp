#pragma once

// Seeded odometry drift, the benchmark's model: each step's increment in the robot frame
// gets Gaussian noise with sigma = along_fraction of the step's length along the motion
// and across_fraction across it, and heading noise with sigma = heading_per_m_rad per
// metre plus turn_fraction of the turn. The drifted run starts at the true first pose.

#include <cstdint>

#include "sceam/geometry/pose2.hpp"
#include "sceam/mapping/seeded_gaussian.hpp"

namespace sceam {

struct OdometryDriftOptions {
  double along_fraction = 0.05;
  double across_fraction = 0.025;
  double heading_per_m_rad = 2.0 * std::numbers::pi / 180.0;
  double turn_fraction = 0.01;
  std::uint64_t seed = 1;
};

class OdometryDrift {
 public:
  explicit OdometryDrift(const OdometryDriftOptions& options = {});

  // Feed the true odometry poses in order; returns the drifted pose for each.
  Pose2 Apply(const Pose2& odometry);

 private:
  OdometryDriftOptions options_;
  SeededGaussian gaussian_;
  bool started_ = false;
  Pose2 last_true_;
  Pose2 last_drifted_;
};

}  // namespace sceam
