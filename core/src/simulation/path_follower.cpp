#include "sceam/simulation/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sceam {

PathFollower::PathFollower(const PathFollowerOptions& options, const DriveOptions& limits)
    : options_(options),
      max_speed_mps_(limits.max_speed_mps),
      max_turn_rate_rad_s_(limits.max_turn_rate_rad_s) {}

void PathFollower::SetPath(std::vector<Point2> path) {
  path_ = std::move(path);
  arc_m_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) {
    arc_m_[i] = arc_m_[i - 1] + (path_[i] - path_[i - 1]).norm();
  }
  progress_m_ = 0.0;
}

double PathFollower::RemainingM() const {
  return path_.empty() ? 0.0 : std::max(0.0, arc_m_.back() - progress_m_);
}

Point2 PathFollower::PointAt(double arc_m) const {
  if (path_.size() == 1 || arc_m <= 0.0) return path_.front();
  if (arc_m >= arc_m_.back()) return path_.back();
  const auto upper = std::upper_bound(arc_m_.begin(), arc_m_.end(), arc_m);
  const std::size_t i = static_cast<std::size_t>(upper - arc_m_.begin());
  const double length = arc_m_[i] - arc_m_[i - 1];
  const double t = length > 0.0 ? (arc_m - arc_m_[i - 1]) / length : 0.0;
  return path_[i - 1] + t * (path_[i] - path_[i - 1]);
}

void PathFollower::Project(const Point2& position) {
  const double window_end = progress_m_ + options_.progress_window_m;
  double best_distance = (PointAt(progress_m_) - position).norm();
  double best_arc = progress_m_;
  for (std::size_t i = 1; i < path_.size(); ++i) {
    if (arc_m_[i] < progress_m_) continue;
    if (arc_m_[i - 1] > window_end) break;
    const Point2 a = path_[i - 1], edge = path_[i] - path_[i - 1];
    const double length_squared = edge.squaredNorm();
    double t = length_squared > 0.0 ? (position - a).dot(edge) / length_squared : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double arc =
        std::clamp(arc_m_[i - 1] + t * std::sqrt(length_squared), progress_m_, window_end);
    const double distance = (PointAt(arc) - position).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best_arc = arc;
    }
  }
  progress_m_ = best_arc;
}

DriveCommand PathFollower::Command(const Pose2& pose) {
  if (path_.empty()) return {};
  Project(pose.Translation());
  const Point2 carrot = PointAt(progress_m_ + options_.lookahead_m);
  const Point2 to_carrot = carrot - pose.Translation();
  if (to_carrot.norm() < 1e-6) return {};
  const double heading_error =
      NormalizeAngle(std::atan2(to_carrot.y(), to_carrot.x()) - pose.theta);
  const double turn_rate = std::clamp(options_.heading_gain * heading_error, -max_turn_rate_rad_s_,
                                      max_turn_rate_rad_s_);
  if (std::abs(heading_error) > options_.turn_in_place_rad) return {0.0, turn_rate};
  const double remaining = std::max(RemainingM(), to_carrot.norm());
  const double ramp = std::min(1.0, remaining / options_.slow_down_m);
  const double speed =
      std::max(options_.min_speed_mps, max_speed_mps_ * ramp) * std::cos(heading_error);
  return {speed, turn_rate};
}

}  // namespace sceam
