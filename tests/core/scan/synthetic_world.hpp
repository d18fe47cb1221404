#pragma once

// Synthetic worlds for the mapping tests: a small house whose free space is known exactly,
// scans ray cast in it with seeded range noise, and a loop through all of its rooms.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/mapping/seeded_gaussian.hpp"
#include "sceam/polygon/polygon_ops.hpp"
#include "sceam/scan/laser_scan.hpp"

namespace sceam::testing {

inline Ring Box(double min_x, double min_y, double max_x, double max_y) {
  return {{min_x, min_y}, {max_x, min_y}, {max_x, max_y}, {min_x, max_y}};
}

// 12 m x 8 m inside: three rooms joined by 1 m doors, walls 0.2 m thick, and a
// 0.6 m x 0.6 m pillar in the middle of the right-hand room.
inline MultiPolygon HouseFreeSpace() {
  Polygon house{Box(0, 0, 12, 8),
                {Box(5.9, 0, 6.1, 3.0), Box(5.9, 4.0, 6.1, 8.0),  // door y in [3, 4]
                 Box(0, 4.4, 2.0, 4.6), Box(3.0, 4.4, 5.9, 4.6),  // door x in [2, 3]
                 Box(8.7, 3.7, 9.3, 4.3)}};                       // the pillar
  return Normalize({house});
}

inline Ring HousePillar() { return Box(8.7, 3.7, 9.3, 4.3); }

// Walls that fall exactly on cell borders would make every noisy hit a coin toss between
// two cells; tests that score cells move the world off the grid's lattice.
inline MultiPolygon Translated(MultiPolygon world, const Point2& offset) {
  for (Polygon& polygon : world) {
    for (Point2& p : polygon.outer) p += offset;
    for (Ring& hole : polygon.holes) {
      for (Point2& p : hole) p += offset;
    }
  }
  return world;
}

inline std::vector<Pose2> Translated(std::vector<Pose2> poses, const Point2& offset) {
  for (Pose2& pose : poses) pose.x += offset.x(), pose.y += offset.y();
  return poses;
}

struct ScanSpec {
  double angle_min_rad = -0.75 * std::numbers::pi;  // a 270 degree fan
  double angle_increment_rad = std::numbers::pi / 360.0;
  int beams = 541;
  double range_max_m = 20.0;
  double noise_sigma_m = 0.01;
};

// Distance along the ray to the first wall, or infinity.
inline double CastRay(const MultiPolygon& world, const Point2& origin, const Point2& direction) {
  double nearest = std::numeric_limits<double>::infinity();
  ForEachEdge(world, [&](const Point2& a, const Point2& b) {
    const Point2 edge = b - a;
    const double denominator = direction.x() * edge.y() - direction.y() * edge.x();
    if (std::abs(denominator) < 1e-12) return;
    const Point2 to_a = a - origin;
    const double t = (to_a.x() * edge.y() - to_a.y() * edge.x()) / denominator;
    const double u = (to_a.x() * direction.y() - to_a.y() * direction.x()) / denominator;
    if (t > 0.0 && u >= 0.0 && u <= 1.0) nearest = std::min(nearest, t);
  });
  return nearest;
}

inline LaserScan CastScan(const MultiPolygon& world, const Pose2& sensor_pose, const ScanSpec& spec,
                          SeededGaussian& noise, std::uint64_t seq = 0) {
  LaserScan scan;
  scan.seq = seq;
  scan.stamp_s = 0.1 * static_cast<double>(seq);
  scan.angle_min_rad = spec.angle_min_rad;
  scan.angle_increment_rad = spec.angle_increment_rad;
  scan.angle_max_rad = spec.angle_min_rad + (spec.beams - 1) * spec.angle_increment_rad;
  scan.range_min_m = 0.05;
  scan.range_max_m = spec.range_max_m;
  scan.ranges.resize(spec.beams);
  for (int i = 0; i < spec.beams; ++i) {
    const double angle = sensor_pose.theta + scan.BeamAngle(i);
    const double range =
        CastRay(world, sensor_pose.Translation(), {std::cos(angle), std::sin(angle)});
    const double noisy = range + noise.Sample(spec.noise_sigma_m);
    scan.ranges[i] = range <= spec.range_max_m ? static_cast<float>(noisy) : kNoReturn;
  }
  return scan;
}

// Poses every step_m along the waypoints, facing the way ahead, turning on the spot at
// each waypoint in steps of at most turn_step_rad.
inline std::vector<Pose2> PathThrough(const std::vector<Point2>& waypoints, double step_m = 0.1,
                                      double turn_step_rad = 0.17) {
  std::vector<Pose2> poses;
  double heading =
      std::atan2(waypoints[1].y() - waypoints[0].y(), waypoints[1].x() - waypoints[0].x());
  for (std::size_t w = 0; w + 1 < waypoints.size(); ++w) {
    const Point2 a = waypoints[w], b = waypoints[w + 1];
    const double target = std::atan2(b.y() - a.y(), b.x() - a.x());
    const double turn = NormalizeAngle(target - heading);
    const int turn_steps = static_cast<int>(std::ceil(std::abs(turn) / turn_step_rad));
    for (int i = 1; i <= turn_steps; ++i) {
      poses.push_back({a.x(), a.y(), NormalizeAngle(heading + turn * i / turn_steps)});
    }
    heading = target;
    const int steps = std::max(1, static_cast<int>(std::round((b - a).norm() / step_m)));
    for (int i = w == 0 ? 0 : 1; i <= steps; ++i) {
      const Point2 p = a + (b - a) * (static_cast<double>(i) / steps);
      poses.push_back({p.x(), p.y(), heading});
    }
  }
  return poses;
}

// Through all three rooms and around the pillar, ending where it started.
inline std::vector<Pose2> HouseLoop(double step_m = 0.1) {
  return PathThrough({{1.5, 2.0},
                      {4.5, 2.0},
                      {4.5, 3.5},
                      {7.5, 3.5},
                      {7.5, 1.5},
                      {10.5, 1.5},
                      {10.5, 6.5},
                      {7.5, 6.5},
                      {7.5, 3.5},
                      {2.5, 3.5},
                      {2.5, 6.5},
                      {4.5, 6.5},
                      {2.5, 6.5},
                      {2.5, 3.5},
                      {1.5, 2.0}},
                     step_m);
}

}  // namespace sceam::testing
