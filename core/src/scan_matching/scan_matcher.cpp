#include "sceam/scan_matching/scan_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "sceam/scan_matching/scan_normals.hpp"

namespace sceam {

void DecimateInOrder(const std::vector<Point2>& points, double spacing_m, double max_range_m,
                     std::vector<Point2>& out) {
  out.clear();
  const double spacing_squared = spacing_m * spacing_m;
  const double max_range_squared = max_range_m * max_range_m;
  for (const Point2& p : points) {
    if (p.squaredNorm() > max_range_squared) continue;
    if (out.empty() || (p - out.back()).squaredNorm() >= spacing_squared) out.push_back(p);
  }
}

ScanMatcher::ScanMatcher(const ScanMatcherOptions& options)
    : options_(options), icp_(options.icp) {}

MatchResult ScanMatcher::Match(const std::vector<Point2>& points, const Pose2& prior,
                               const Eigen::Matrix3d& prior_information) {
  MatchResult result{prior, MatchStatus::kFirstScan, {}};
  if (!icp_.HasTarget()) return result;
  // Normals from the map's spacing, then every decimation_m-th point keeps its normal.
  DecimateInOrder(points, options_.map_spacing_m, options_.max_range_m, fine_);
  const std::vector<Point2> normals = ScanOrderNormals(fine_);
  source_.clear();
  source_normals_.clear();
  const double spacing_squared = options_.decimation_m * options_.decimation_m;
  for (std::size_t i = 0; i < fine_.size(); ++i) {
    if (!source_.empty() && (fine_[i] - source_.back()).squaredNorm() < spacing_squared) continue;
    source_.push_back(fine_[i]);
    source_normals_.push_back(normals[i]);
  }
  if (source_.size() < options_.min_points) {
    result.status = MatchStatus::kTooFewPoints;
    return result;
  }
  result.icp = icp_.Align(source_, source_normals_, prior, prior_information);
  if (result.icp.termination == IcpTermination::kFailed) {
    result.status = MatchStatus::kNotConverged;
    return result;
  }
  if (result.icp.inlier_fraction < options_.min_inlier_fraction ||
      result.icp.inlier_rms_m > options_.max_inlier_rms_m) {
    result.status = MatchStatus::kRejectedFitness;
    return result;
  }
  const Pose2 correction = Between(prior, result.icp.transform);
  if (std::hypot(correction.x, correction.y) > options_.max_correction_m ||
      std::abs(correction.theta) > options_.max_correction_rad) {
    result.status = MatchStatus::kRejectedCorrection;
    return result;
  }
  result.pose = result.icp.transform;
  result.status = MatchStatus::kMatched;
  return result;
}

void ScanMatcher::Insert(const std::vector<Point2>& points, const Pose2& pose) {
  if (has_keyframe_) {
    const Pose2 motion = Between(last_keyframe_pose_, pose);
    if (std::hypot(motion.x, motion.y) < options_.keyframe_translation_m &&
        std::abs(motion.theta) < options_.keyframe_rotation_rad) {
      return;
    }
  }
  DecimateInOrder(points, options_.map_spacing_m, options_.max_range_m, fine_);
  if (fine_.empty()) return;
  // Normals come from the scan's own order, before the keyframes are merged.
  const std::vector<Point2> normals = ScanOrderNormals(fine_);
  const Pose2 rotation{0.0, 0.0, pose.theta};
  std::vector<Point2> map_points, map_normals;
  map_points.reserve(fine_.size());
  map_normals.reserve(fine_.size());
  for (std::size_t i = 0; i < fine_.size(); ++i) {
    map_points.push_back(pose * fine_[i]);
    map_normals.push_back(rotation * normals[i]);
  }
  map_.Insert(map_points, map_normals);
  ++keyframe_count_;
  has_keyframe_ = true;
  last_keyframe_pose_ = pose;
  UpdateSearch(pose);
}

void ScanMatcher::UpdateSearch(const Pose2& pose) {
  const std::size_t recent = map_.size() - recent_begin_;
  if (!has_base_ || (pose.Translation() - base_centre_).norm() > options_.rebuild_distance_m ||
      recent > options_.max_recent_points) {
    local_map_.clear();
    local_normals_.clear();
    map_.Gather(pose.Translation(), options_.local_map_radius_m, local_map_, local_normals_);
    icp_.SetTarget(local_map_, local_normals_);
    has_base_ = icp_.HasTarget();
    base_centre_ = pose.Translation();
    recent_begin_ = map_.size();
    return;
  }
  const auto first = map_.points().begin() + static_cast<std::ptrdiff_t>(recent_begin_);
  const auto first_normal = map_.normals().begin() + static_cast<std::ptrdiff_t>(recent_begin_);
  icp_.SetRecent(std::vector<Point2>(first, map_.points().end()),
                 std::vector<Point2>(first_normal, map_.normals().end()));
}

}  // namespace sceam
