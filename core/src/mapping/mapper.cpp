#include "sceam/mapping/mapper.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sceam {
namespace {

// Inverse covariance, in the map frame, of a pose predicted by the odometry step `step`
// from a robot at heading `heading_rad`.
Eigen::Matrix3d PriorInformation(const Pose2& step, double heading_rad,
                                 const OdometryNoiseOptions& noise) {
  const double length = std::hypot(step.x, step.y);
  const double along = std::max(noise.min_translation_m, noise.along_fraction * length);
  const double across = std::max(noise.min_translation_m, noise.across_fraction * length);
  const double turn =
      std::max(noise.min_rotation_rad,
               noise.heading_per_m_rad * length + noise.turn_fraction * std::abs(step.theta));
  // Along and across the robot's heading.
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  Eigen::Matrix2d axes;
  axes << c, -s, s, c;
  const Eigen::Matrix2d translation_information =
      axes * Eigen::Vector2d(1.0 / (along * along), 1.0 / (across * across)).asDiagonal() *
      axes.transpose();
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  information.topLeftCorner<2, 2>() = translation_information;
  information(2, 2) = 1.0 / (turn * turn);
  return information;
}

}  // namespace

Mapper::Mapper(const MapperOptions& options)
    : options_(options),
      grid_(options.grid),
      matcher_(options.matcher),
      polygon_map_(options.polygon),
      trajectory_(options.trajectory) {}

Result<ScanOutcome> Mapper::AddScan(const LaserScan& scan, const Pose2& odometry) {
  if (Result<Valid> valid = ValidateScan(scan, options_.limits); !valid) return valid.error();
  if (Result<Valid> valid = ValidatePose(odometry, options_.limits, "pose"); !valid) {
    return valid.error();
  }
  if (last_seq_) {
    if (scan.seq == *last_seq_) return ScanOutcome{false, last_pose_, last_status_, revision_};
    if (scan.seq < *last_seq_) {
      return InputError{"seq", std::to_string(scan.seq) + " goes backwards (last was " +
                                   std::to_string(*last_seq_) + ")"};
    }
  }

  // The first scan fixes the map frame to the odometry frame; later ones are predicted by
  // the odometry increment from the last corrected pose.
  const bool first = !last_seq_.has_value();
  const Pose2 step = first ? Pose2{} : Between(last_odometry_, odometry);
  const Pose2 prior = first ? odometry : last_pose_ * step;
  const Pose2& offset = options_.sensor_offset;
  points_ = ScanPoints(scan);
  MatchResult match{prior * offset, MatchStatus::kFirstScan, {}};
  if (!options_.use_scan_matching) {
    match.status = MatchStatus::kDisabled;
  } else {
    match = matcher_.Match(points_, prior * offset,
                           PriorInformation(step, last_pose_.theta, options_.odometry_noise));
  }
  const Pose2 sensor_pose = match.pose;
  const Pose2 pose = sensor_pose * offset.Inverse();
  if (Result<Valid> valid = ValidatePose(pose, options_.limits, "pose"); !valid) {
    return valid.error();
  }
  // The only step that can still fail; it changes nothing when it does.
  if (Result<Valid> inserted = grid_.Insert(scan, sensor_pose); !inserted) {
    return inserted.error();
  }
  if (options_.use_scan_matching) matcher_.Insert(points_, sensor_pose);
  polygon_map_.AddScan(scan, sensor_pose);
  trajectory_.Append(scan.stamp_s, pose, match.status);
  if (IsRejected(match.status)) ++rejected_matches_;
  last_seq_ = scan.seq;
  last_odometry_ = odometry;
  last_pose_ = pose;
  last_status_ = match.status;
  ++revision_;
  return ScanOutcome{true, pose, match.status, revision_};
}

}  // namespace sceam
