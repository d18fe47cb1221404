#pragma once

// Planar ICP (Besl & McKay 1992) with the point-to-line error of Censi's PLICP ("An ICP
// variant using a point-to-line metric", ICRA 2008), run by PCL's IterativeClosestPoint:
// PCL owns the iteration, correspondence search and convergence tests; this file adds a
// 2D (x, y, yaw) Gauss-Newton point-to-line step and a single-threaded 2D k-d tree (PCL's
// FLANN tree opens an OpenMP region per query, which costs more than the query).
// This header is PCL's firewall: only Eigen and std types cross it, and only
// icp_scan_matcher.cpp includes PCL. That file is libsceam_icp.so, built with hidden
// visibility (core/CMakeLists.txt says why); the class is its one export.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"

namespace sceam {

struct IcpOptions {
  double max_correspondence_distance_m = 0.5;
  int max_iterations = 30;  // the budget
  // Converged when one iteration moves less than 1 mm and 1 mrad: Gauss-Newton steps on
  // the point-to-line error shrink fast, so what is left after such a step is far
  // smaller (PCL compares the squared translation, and the rotation's cosine in float,
  // which cannot resolve rotations below ~3e-4 rad).
  double transformation_epsilon_m2 = 1e-6;
  double rotation_epsilon_rad = 1e-3;
  double relative_mse_epsilon = 1e-6;  // PCL's "euclidean fitness epsilon"
  // Residuals beyond this are down-weighted (Huber), so clutter cannot drag the match.
  double huber_m = 0.05;
  // The standard deviation of one point's residual, which weighs the scan against the
  // prior's information in the Gauss-Newton step.
  double point_sigma_m = 0.03;
  // A pair whose source and target normals differ by more than this is not a
  // correspondence (PLICP's compatibility test): it keeps points off the wrong side of
  // a corner or a thin wall, the local minima that plain nearest neighbours fall into.
  double max_normal_angle_rad = 0.5;
  double inlier_distance_m = 0.1;  // for the quality report
};

enum class IcpTermination {
  kConverged,        // the transform stopped changing
  kBudgetExhausted,  // max_iterations reached; the last estimate is returned
  kFailed,           // no target, too few correspondences or a degenerate estimate
};

struct IcpResult {
  Pose2 transform;  // maps source points into the target frame
  IcpTermination termination = IcpTermination::kFailed;
  int iterations = 0;
  double inlier_fraction = 0.0;  // of source points within inlier_distance_m of the target
  double inlier_rms_m = 0.0;     // point-to-line residual of those inliers
};

class __attribute__((visibility("default"))) IcpScanMatcher {
 public:
  explicit IcpScanMatcher(const IcpOptions& options = {});
  ~IcpScanMatcher();
  IcpScanMatcher(IcpScanMatcher&&) noexcept;
  IcpScanMatcher& operator=(IcpScanMatcher&&) noexcept;

  // normals[i] is the unit normal of the surface at target[i]. Builds the search tree
  // once; every Align until the next SetTarget reuses it. Drops the recent points.
  void SetTarget(const std::vector<Point2>& target, const std::vector<Point2>& normals);
  // Replaces a second, small set of target points searched beside the first, so that a
  // growing map costs a small tree per keyframe instead of rebuilding the large one.
  void SetRecent(const std::vector<Point2>& recent, const std::vector<Point2>& normals);
  bool HasTarget() const;

  // prior_information: inverse covariance of (x, y, theta) of the guess in the target
  // frame; zero for plain ICP. With it each step minimises the scan's point-to-line error
  // plus the Mahalanobis distance from the guess (a MAP estimate), so directions the scan
  // cannot see (a corridor's axis) stay where odometry put them.
  // source_normals: one per source point (zero where unknown), or empty.
  IcpResult Align(const std::vector<Point2>& source, const std::vector<Point2>& source_normals,
                  const Pose2& initial_guess,
                  const Eigen::Matrix3d& prior_information = Eigen::Matrix3d::Zero());

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sceam
