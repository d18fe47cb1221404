#include "sceam/mapping/trajectory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sceam {

Trajectory::Trajectory(const TrajectoryOptions& options) : options_(options) {}

void Trajectory::AddNode(const Point2& position) {
  if (options_.node_spacing_m > 0.0) {
    // Half tau: two nodes a whole tau apart never share a cell, so a first pass keeps all.
    const double cell_m = options_.node_spacing_m / 2.0;
    const auto cell = [&](double metres) {
      // Clamped so that no finite coordinate overflows the cast.
      const double index = std::clamp(std::floor(metres / cell_m), -2.0e9, 2.0e9);
      return static_cast<std::uint32_t>(static_cast<std::int32_t>(index));
    };
    const std::uint64_t key =
        (std::uint64_t{cell(position.x())} << 32) | std::uint64_t{cell(position.y())};
    if (!node_cells_.insert(key).second) return;
  }
  nodes_.push_back(position);
}

void Trajectory::KeepRecentPoses(std::size_t count) {
  count = std::max<std::size_t>(count, 1);
  if (poses_.size() < 2 * count) return;
  const std::size_t forget = poses_.size() - count;
  poses_.erase(poses_.begin(), poses_.begin() + static_cast<std::ptrdiff_t>(forget));
  forgotten_poses_ += forget;
}

void Trajectory::Append(double stamp_s, const Pose2& pose, MatchStatus status) {
  const Point2 position = pose.Translation();
  if (pose_count() == 0) {
    AddNode(position);
    to_next_node_m_ = options_.node_spacing_m;
  } else {
    const Point2 previous = poses_.back().pose.Translation();
    const double step = (position - previous).norm();
    if (options_.node_spacing_m > 0.0) {
      // Nodes fall every node_spacing_m of path, wherever that is along this step.
      double along = to_next_node_m_;
      while (along <= step) {
        AddNode(previous + (position - previous) * (along / step));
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
