#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "sceam/tsp/open_path.hpp"

namespace sceam::testing {

// Euclidean distances between `nodes` points drawn uniformly in a 20 m x 12 m box (the
// reference's benchmark instances); node 0 plays the robot.
inline Eigen::MatrixXd RandomInstance(int nodes, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  auto unit = [&random] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < nodes; ++i) points.emplace_back(20.0 * unit(), 12.0 * unit());
  Eigen::MatrixXd distances(nodes, nodes);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < nodes; ++j) distances(i, j) = (points[i] - points[j]).norm();
  }
  return distances;
}

// The obvious oracle: every order of the goals.
inline double BruteForceOpenPath(const Eigen::MatrixXd& distances) {
  std::vector<int> order(static_cast<std::size_t>(distances.rows() - 1));
  std::iota(order.begin(), order.end(), 1);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, OpenPathLength(distances, order));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

}  // namespace sceam::testing
