#pragma once

// Goal orders are open paths: they start at node 0 of a distance matrix (the robot) and
// visit every other node once without returning, since a robot that explores has no
// reason to come back (the method's tour left the robot out and closed the loop).
// Distance matrices are square, symmetric and non-negative, in metres.

#include <Eigen/Core>
#include <limits>
#include <span>
#include <vector>

namespace sceam {

struct OpenPath {
  std::vector<int> order;  // the nodes 1..n-1 in visiting order (node 0 is implicit)
  double length = std::numeric_limits<double>::infinity();
};

// d(0, order[0]) + d(order[0], order[1]) + ...; 0 for an empty order.
double OpenPathLength(const Eigen::MatrixXd& distances, std::span<const int> order);

// Whether `order` holds each of the nodes 1..node_count-1 exactly once.
bool IsOpenPathOrder(std::span<const int> order, int node_count);

}  // namespace sceam
