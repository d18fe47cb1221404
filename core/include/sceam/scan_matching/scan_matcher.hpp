#pragma once

// Scan-to-local-map matching: the new scan is aligned by ICP to the points of the
// keyframes around it, starting from the odometry prior (as MRPT's icp-slam matches
// against its points map, but with keyframes every 0.3 m rather than 1.2 m). A match that lands too
// little of the scan on the map, or that moves the prior implausibly far, is rejected and the prior
// is kept. Every scan's points can still be inserted, so that a run of rejections does not freeze
// the map the next scans are matched against (the failure FINDINGS.md saw in MRPT's icp-slam on
// ACES).

#include <cstddef>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/scan_matching/icp_scan_matcher.hpp"
#include "sceam/scan_matching/match_status.hpp"
#include "sceam/scan_matching/point_map.hpp"

namespace sceam {

struct ScanMatcherOptions {
  IcpOptions icp;
  double decimation_m = 0.1;  // spacing of the scan points that are matched
  double max_range_m = 30.0;  // farther returns carry the angular error metres away
  std::size_t min_points = 20;
  // A scan becomes a keyframe of the local map after this much motion.
  double keyframe_translation_m = 0.3;
  double keyframe_rotation_rad = 0.2;
  // The local map: the point map within this radius of the sensor, however old. Old
  // points are what pull a revisit back onto the first map of a place.
  double local_map_radius_m = 20.0;
  // The large search tree is rebuilt after this much motion or this many new points;
  // points added in between go into a small tree rebuilt per keyframe.
  double rebuild_distance_m = 4.0;
  std::size_t max_recent_points = 3'000;
  // The point map keeps one point per cell of this size. Point-to-line matching needs no
  // denser target, and wider spacing gives the normals a longer baseline.
  double map_spacing_m = 0.1;
  // Acceptance of a match.
  double min_inlier_fraction = 0.5;  // of the matched points within icp.inlier_distance_m
  double max_inlier_rms_m = 0.05;
  double max_correction_m = 0.5;  // between the prior and the match
  double max_correction_rad = 0.35;
};

struct MatchResult {
  Pose2 pose;  // the sensor's pose in the map frame
  MatchStatus status = MatchStatus::kFirstScan;
  IcpResult icp;
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options = {});

  // points: the scan's returns in the sensor frame; prior: the sensor's predicted pose;
  // prior_information: the prior's inverse covariance in the map frame (see IcpScanMatcher).
  MatchResult Match(const std::vector<Point2>& points, const Pose2& prior,
                    const Eigen::Matrix3d& prior_information = Eigen::Matrix3d::Zero());
  // Records the scan at its final pose; it joins the local map when it is a keyframe.
  void Insert(const std::vector<Point2>& points, const Pose2& pose);

  std::size_t keyframe_count() const { return keyframe_count_; }
  const PointMap& point_map() const { return map_; }

 private:
  void UpdateSearch(const Pose2& pose);

  ScanMatcherOptions options_;
  IcpScanMatcher icp_;
  PointMap map_;
  std::size_t keyframe_count_ = 0;
  bool has_keyframe_ = false;
  Pose2 last_keyframe_pose_;
  bool has_base_ = false;
  Point2 base_centre_{0.0, 0.0};
  std::size_t recent_begin_ = 0;  // map_ points from here on are in the small tree
  std::vector<Point2> local_map_;
  std::vector<Point2> local_normals_;
  std::vector<Point2> fine_;  // reused buffers
  std::vector<Point2> source_;
  std::vector<Point2> source_normals_;
};

// Keeps a point when it lies at least spacing_m from the last kept one (beam order).
void DecimateInOrder(const std::vector<Point2>& points, double spacing_m, double max_range_m,
                     std::vector<Point2>& out);

}  // namespace sceam
