#pragma once

// A planar LIDAR like the method's: exact ray casting against the world's walls, then
// Gaussian range noise and random dropouts (no return), all drawn from the options' seed
// so that a run repeats bit for bit. Beams cover the field of view evenly from
// -fov/2 (beam 0) counter-clockwise; a full turn has no duplicated beam.

#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "sceam/geometry/pose2.hpp"
#include "sceam/mapping/seeded_gaussian.hpp"
#include "sceam/scan/laser_scan.hpp"
#include "sceam/simulation/wall_index.hpp"

namespace sceam {

struct LidarOptions {
  int beams = 720;
  double field_of_view_rad = 2.0 * std::numbers::pi;
  double range_min_m = 0.15;
  double range_max_m = 18.0;
  double rate_hz = 10.0;
  double range_noise_sigma_m = 0.01;
  double dropout_probability = 0.01;
  std::uint64_t seed = 1;
};

class SimulatedLidar {
 public:
  SimulatedLidar(const WallIndex& walls, const LidarOptions& options);

  // The scan seen from sensor_pose (the laser's pose in the world frame).
  LaserScan Scan(const Pose2& sensor_pose, double stamp_s, std::uint64_t seq);

  const LidarOptions& options() const { return options_; }

 private:
  // Uniform in [0, 1) from the engine's top 53 bits: the same on every library.
  double Uniform() { return static_cast<double>(dropout_engine_() >> 11) * 0x1.0p-53; }

  const WallIndex& walls_;
  LidarOptions options_;
  std::vector<Point2> beam_directions_;  // unit vectors in the sensor frame
  SeededGaussian noise_;
  std::mt19937_64 dropout_engine_;
};

}  // namespace sceam
