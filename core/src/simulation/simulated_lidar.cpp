#include "sceam/simulation/simulated_lidar.hpp"

#include <cassert>
#include <cmath>
#include <optional>

namespace sceam {

SimulatedLidar::SimulatedLidar(const WallIndex& walls, const LidarOptions& options)
    : walls_(walls),
      options_(options),
      noise_(options.seed),
      // A second stream, so that changing the dropout rate leaves the noise untouched.
      dropout_engine_(options.seed ^ 0x9E3779B97F4A7C15ULL) {
  assert(options.beams > 0 && options.range_max_m > options.range_min_m);
  const double increment = options.field_of_view_rad / options.beams;
  for (int i = 0; i < options.beams; ++i) {
    const double angle = -options.field_of_view_rad / 2.0 + i * increment;
    beam_directions_.emplace_back(std::cos(angle), std::sin(angle));
  }
}

LaserScan SimulatedLidar::Scan(const Pose2& sensor_pose, double stamp_s, std::uint64_t seq) {
  LaserScan scan;
  scan.seq = seq;
  scan.stamp_s = stamp_s;
  scan.angle_increment_rad = options_.field_of_view_rad / options_.beams;
  scan.angle_min_rad = -options_.field_of_view_rad / 2.0;
  scan.angle_max_rad = scan.angle_min_rad + (options_.beams - 1) * scan.angle_increment_rad;
  scan.range_min_m = options_.range_min_m;
  scan.range_max_m = options_.range_max_m;
  scan.ranges.resize(options_.beams);
  // Cast a little beyond range_max so that noise can push a wall just inside the range.
  const double cast_range = options_.range_max_m + 4.0 * options_.range_noise_sigma_m;
  const double c = std::cos(sensor_pose.theta), s = std::sin(sensor_pose.theta);
  for (int i = 0; i < options_.beams; ++i) {
    const Point2& beam = beam_directions_[i];
    const Point2 direction(c * beam.x() - s * beam.y(), s * beam.x() + c * beam.y());
    const std::optional<double> hit =
        walls_.CastAlong(sensor_pose.Translation(), direction, cast_range);
    // Both draws happen for every beam, so one beam's outcome never shifts the next one's.
    const double noise = noise_.Sample(options_.range_noise_sigma_m);
    const bool dropped = Uniform() < options_.dropout_probability;
    const double range = hit ? *hit + noise : 0.0;
    const bool valid =
        hit && !dropped && range >= options_.range_min_m && range <= options_.range_max_m;
    scan.ranges[i] = valid ? static_cast<float>(range) : kNoReturn;
  }
  return scan;
}

}  // namespace sceam
