#include "sceam/mapping/trajectory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sceam {

Trajectory::Trajectory(const TrajectoryOptions& options) : options_(options) {}

void Trajectory::Append(double stamp_s, const Pose2& pose, MatchStatus status) {
  const Point2 position = pose.Translation();
  if (poses_.empty()) {
    nodes_.push_back(position);
    to_next_node_m_ = options_.node_spacing_m;
  } else {
    const Point2 previous = poses_.back().pose.Translation();
    const double step = (position - previous).norm();
    if (options_.node_spacing_m > 0.0) {
      // Nodes fall every node_spacing_m of path, wherever that is along this step.
      double along = to_next_node_m_;
      while (along <= step) {
        nodes_.push_back(previous + (position - previous) * (along / step));
        along += options_.node_spacing_m;
      }
      to_next_node_m_ = along - step;
    }
    length_m_ += step;
  }
  poses_.push_back({stamp_s, pose, status});
}

double RmsPositionError(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth) {
  assert(estimate.size() == truth.size());
  const std::size_t n = std::min(estimate.size(), truth.size());
  if (n == 0) return 0.0;
  double sum_squared = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_squared += (estimate[i].Translation() - truth[i].Translation()).squaredNorm();
  }
  return std::sqrt(sum_squared / static_cast<double>(n));
}

}  // namespace sceam
