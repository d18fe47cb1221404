// The only file that includes PCL. It is compiled for PCL's own (baseline x86-64) ISA so
// that Eigen's alignment assumptions match the Debian binaries it calls into, and it is a
// shared object of its own so that its Eigen copies never meet the AVX files' ones.
#include "sceam/scan_matching/icp_scan_matcher.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation.h>
#include <pcl/search/kdtree.h>
#include <nanoflann.hpp>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace sceam {
namespace {

using Point = pcl::PointNormal;
// Points per k-d tree leaf: larger leaves build faster and cost little per query in 2D.
constexpr std::size_t kLeafSize = 16;
using Cloud = pcl::PointCloud<Point>;

// Two 2D k-d trees (nanoflann) behind PCL's search interface: one over the cloud's first
// `base` points, rebuilt rarely, and one over the rest, rebuilt per keyframe. Exact and
// single-threaded.
class PlanarSearch : public pcl::search::KdTree<Point> {
 public:
  // Indexes points [0, base) and [base, size) separately.
  void Build(const Cloud::ConstPtr& cloud, std::size_t base, bool rebuild_base) {
    input_ = cloud;
    if (rebuild_base || !base_index_) {
      base_ = {cloud.get(), 0, base};
      base_index_ =
          std::make_unique<Index>(2, base_, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
      base_index_->buildIndex();
    }
    base_.cloud = cloud.get();
    recent_ = {cloud.get(), base, cloud->size() - base};
    recent_index_.reset();
    if (recent_.count > 0) {
      recent_index_ =
          std::make_unique<Index>(2, recent_, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
      recent_index_->buildIndex();
    }
  }

  void setInputCloud(const Cloud::ConstPtr& cloud, const pcl::IndicesConstPtr& = {}) override {
    Build(cloud, cloud->size(), true);
  }

  // Only k = 1 is used by ICP and the quality report.
  int nearestKSearch(const Point& point, int, pcl::Indices& indices,
                     std::vector<float>& squared_distances) const override {
    const float query[2] = {point.x, point.y};
    std::uint32_t best = 0;
    float best_distance = std::numeric_limits<float>::infinity();
    std::size_t found = 0;
    if (base_.count > 0) {
      found += base_index_->knnSearch(query, 1, &best, &best_distance);
    }
    if (recent_index_) {
      std::uint32_t index = 0;
      float distance = 0.0f;
      if (recent_index_->knnSearch(query, 1, &index, &distance) > 0) {
        ++found;
        if (distance < best_distance)
          best = index + static_cast<std::uint32_t>(recent_.first), best_distance = distance;
      }
    }
    indices.assign(1, static_cast<pcl::index_t>(best));
    squared_distances.assign(1, best_distance);
    if (found == 0) indices.clear(), squared_distances.clear();
    return found > 0 ? 1 : 0;
  }

  int radiusSearch(const Point&, double, pcl::Indices& indices, std::vector<float>& distances,
                   unsigned int) const override {
    // Nothing in ICP's point-to-point pipeline asks for it; refuse rather than guess.
    indices.clear();
    distances.clear();
    return 0;
  }

 private:
  struct Adaptor {
    const Cloud* cloud = nullptr;
    std::size_t first = 0;
    std::size_t count = 0;
    std::size_t kdtree_get_point_count() const { return count; }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const {
      return dim == 0 ? (*cloud)[first + i].x : (*cloud)[first + i].y;
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                                    Adaptor, 2, std::uint32_t>;
  Adaptor base_;
  Adaptor recent_;
  std::unique_ptr<Index> base_index_;
  std::unique_ptr<Index> recent_index_;
};

// One Gauss-Newton step of the point-to-line error over (x, y, yaw), rotating about the
// correspondences' centroid so that rotation and translation decouple, with Huber
// weights and the prior's Mahalanobis term. PCL calls it once per iteration and applies
// the returned increment on the left; the estimator keeps the running product to know
// how far the estimate has moved from the guess.
class PointToLine2D : public pcl::registration::TransformationEstimation<Point, Point, float> {
 public:
  explicit PointToLine2D(const IcpOptions& options)
      : options_(options), min_normal_agreement_(std::cos(options.max_normal_angle_rad)) {}

  void Reset(const Eigen::Vector3d& guess, const Eigen::Matrix3d& information) {
    guess_ = guess;
    current_ = guess;
    information_ = information * options_.point_sigma_m * options_.point_sigma_m;
  }

  void estimateRigidTransformation(const Cloud& source, const Cloud& target,
                                   const pcl::Correspondences& correspondences,
                                   Matrix4& transform) const override {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const pcl::Correspondence& c : correspondences) {
      centroid += Eigen::Vector2d(source[c.index_query].x, source[c.index_query].y);
    }
    centroid /= std::max<double>(1.0, static_cast<double>(correspondences.size()));
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    const double huber = options_.huber_m;
    for (const pcl::Correspondence& c : correspondences) {
      const Point& p = source[c.index_query];
      const Point& q = target[c.index_match];
      const Eigen::Vector2d normal(q.normal_x, q.normal_y);
      if (normal.squaredNorm() < 0.5) continue;  // an isolated point: no line to fit
      const double agreement = std::abs(normal.x() * p.normal_x + normal.y() * p.normal_y);
      if (p.normal_x != 0.0f || p.normal_y != 0.0f) {
        if (agreement < min_normal_agreement_) continue;
      }
      const Eigen::Vector2d local = Eigen::Vector2d(p.x, p.y) - centroid;
      const double residual = normal.dot(Eigen::Vector2d(p.x - q.x, p.y - q.y));
      const Eigen::Vector3d jacobian(normal.x(), normal.y(),
                                     normal.dot(Eigen::Vector2d(-local.y(), local.x())));
      const double weight = std::abs(residual) <= huber ? 1.0 : huber / std::abs(residual);
      hessian += weight * jacobian * jacobian.transpose();
      gradient += weight * residual * jacobian;
    }
    // The prior on the pose after this step: T' = step * T moves the pose's translation by
    // t + theta * perp(T.t - centroid) and its heading by theta.
    const Eigen::Vector2d arm = current_.head<2>() - centroid;
    Eigen::Matrix3d prior_jacobian = Eigen::Matrix3d::Identity();
    prior_jacobian(0, 2) = -arm.y();
    prior_jacobian(1, 2) = arm.x();
    Eigen::Vector3d deviation = current_ - guess_;
    deviation.z() = std::remainder(deviation.z(), 2.0 * std::numbers::pi);
    hessian += prior_jacobian.transpose() * information_ * prior_jacobian;
    gradient += prior_jacobian.transpose() * information_ * deviation;
    // A little damping leaves directions nothing constrains at the current estimate.
    hessian.diagonal().array() += 1e-6 * (1.0 + hessian.trace());
    const Eigen::Vector3d step = -hessian.ldlt().solve(gradient);
    const double c = std::cos(step.z()), s = std::sin(step.z());
    Eigen::Matrix2d rotation;
    rotation << c, -s, s, c;
    const Eigen::Vector2d translation = centroid + step.head<2>() - rotation * centroid;
    transform.setIdentity();
    transform.topLeftCorner<2, 2>() = rotation.cast<float>();
    transform.block<2, 1>(0, 3) = translation.cast<float>();
    current_.head<2>() = rotation * current_.head<2>() + translation;
    current_.z() += step.z();
  }

  // The forms without correspondences pair points by index.
  void estimateRigidTransformation(const Cloud& source, const Cloud& target,
                                   Matrix4& transform) const override {
    pcl::Correspondences pairs;
    for (std::size_t i = 0; i < std::min(source.size(), target.size()); ++i) {
      pairs.emplace_back(static_cast<int>(i), static_cast<int>(i), 0.0f);
    }
    estimateRigidTransformation(source, target, pairs, transform);
  }
  void estimateRigidTransformation(const Cloud& source, const pcl::Indices& indices_source,
                                   const Cloud& target, Matrix4& transform) const override {
    estimateRigidTransformation(source, indices_source, target, indices_source, transform);
  }
  void estimateRigidTransformation(const Cloud& source, const pcl::Indices& indices_source,
                                   const Cloud& target, const pcl::Indices& indices_target,
                                   Matrix4& transform) const override {
    pcl::Correspondences pairs;
    for (std::size_t i = 0; i < std::min(indices_source.size(), indices_target.size()); ++i) {
      pairs.emplace_back(indices_source[i], indices_target[i], 0.0f);
    }
    estimateRigidTransformation(source, target, pairs, transform);
  }

 private:
  const IcpOptions& options_;
  double min_normal_agreement_;
  Eigen::Vector3d guess_ = Eigen::Vector3d::Zero();  // (x, y, theta) in the target frame
  Eigen::Matrix3d information_ = Eigen::Matrix3d::Zero();
  mutable Eigen::Vector3d current_ = Eigen::Vector3d::Zero();
};

// PCL keeps the iteration count and the last correspondences protected.
class CountingIcp : public pcl::IterativeClosestPoint<Point, Point> {
 public:
  int iterations() const { return nr_iterations_; }
  const pcl::Correspondences& last_correspondences() const { return *correspondences_; }
};

Point MakePoint(const Point2& p, const Point2& normal = Point2::Zero()) {
  Point point;
  point.x = static_cast<float>(p.x());
  point.y = static_cast<float>(p.y());
  point.z = 0.0f;
  point.normal_x = static_cast<float>(normal.x());
  point.normal_y = static_cast<float>(normal.y());
  point.normal_z = 0.0f;
  point.curvature = 0.0f;
  return point;
}

}  // namespace

struct IcpScanMatcher::Impl {
  IcpOptions options;
  // Clouds are float: coordinates are taken relative to `reference` (the target's mean)
  // so that logs 600 m from their origin keep millimetres.
  Point2 reference{0.0, 0.0};
  Cloud::Ptr target{new Cloud};
  Cloud::Ptr source{new Cloud};
  Cloud aligned;
  std::shared_ptr<PlanarSearch> search{new PlanarSearch};
  CountingIcp icp;
  std::shared_ptr<PointToLine2D> estimator;
  bool has_target = false;
  std::size_t base_size = 0;

  explicit Impl(const IcpOptions& icp_options)
      : options(icp_options), estimator(std::make_shared<PointToLine2D>(options)) {
    icp.setTransformationEstimation(estimator);
    icp.setMaxCorrespondenceDistance(options.max_correspondence_distance_m);
    icp.setMaximumIterations(options.max_iterations);
    icp.setTransformationEpsilon(options.transformation_epsilon_m2);
    icp.setTransformationRotationEpsilon(std::cos(options.rotation_epsilon_rad));
    icp.setEuclideanFitnessEpsilon(options.relative_mse_epsilon);
  }
};

IcpScanMatcher::IcpScanMatcher(const IcpOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
IcpScanMatcher::~IcpScanMatcher() = default;
IcpScanMatcher::IcpScanMatcher(IcpScanMatcher&&) noexcept = default;
IcpScanMatcher& IcpScanMatcher::operator=(IcpScanMatcher&&) noexcept = default;

bool IcpScanMatcher::HasTarget() const { return impl_->has_target; }

void IcpScanMatcher::SetTarget(const std::vector<Point2>& target,
                               const std::vector<Point2>& normals) {
  Impl& impl = *impl_;
  impl.has_target = target.size() >= 3 && normals.size() == target.size();
  impl.base_size = 0;
  if (!impl.has_target) return;
  impl.reference.setZero();
  for (const Point2& p : target) impl.reference += p;
  impl.reference /= static_cast<double>(target.size());
  impl.target = pcl::make_shared<Cloud>();
  impl.target->reserve(target.size());
  for (std::size_t i = 0; i < target.size(); ++i) {
    impl.target->push_back(MakePoint(target[i] - impl.reference, normals[i]));
  }
  impl.base_size = target.size();
  impl.search->Build(impl.target, impl.base_size, /*rebuild_base=*/true);
  impl.icp.setInputTarget(impl.target);
  impl.icp.setSearchMethodTarget(impl.search, /*force_no_recompute=*/true);
}

void IcpScanMatcher::SetRecent(const std::vector<Point2>& recent,
                               const std::vector<Point2>& normals) {
  Impl& impl = *impl_;
  if (!impl.has_target || normals.size() != recent.size()) return;
  // The base points stay where they are, so the base tree stays valid.
  impl.target->resize(impl.base_size);
  for (std::size_t i = 0; i < recent.size(); ++i) {
    impl.target->push_back(MakePoint(recent[i] - impl.reference, normals[i]));
  }
  impl.search->Build(impl.target, impl.base_size, /*rebuild_base=*/false);
  impl.icp.setInputTarget(impl.target);
  impl.icp.setSearchMethodTarget(impl.search, /*force_no_recompute=*/true);
}

IcpResult IcpScanMatcher::Align(const std::vector<Point2>& source,
                                const std::vector<Point2>& source_normals,
                                const Pose2& initial_guess,
                                const Eigen::Matrix3d& prior_information) {
  Impl& impl = *impl_;
  IcpResult result;
  result.transform = initial_guess;
  if (!impl.has_target || source.size() < 3) return result;

  impl.source->clear();
  const bool with_normals = source_normals.size() == source.size();
  for (std::size_t i = 0; i < source.size(); ++i) {
    impl.source->push_back(MakePoint(source[i], with_normals ? source_normals[i] : Point2::Zero()));
  }
  impl.icp.setInputSource(impl.source);
  // The guess, moved into the reference-centred frame of the target cloud.
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  const double c = std::cos(initial_guess.theta), s = std::sin(initial_guess.theta);
  guess(0, 0) = static_cast<float>(c), guess(0, 1) = static_cast<float>(-s);
  guess(1, 0) = static_cast<float>(s), guess(1, 1) = static_cast<float>(c);
  guess(0, 3) = static_cast<float>(initial_guess.x - impl.reference.x());
  guess(1, 3) = static_cast<float>(initial_guess.y - impl.reference.y());
  impl.estimator->Reset(Eigen::Vector3d(guess(0, 3), guess(1, 3), initial_guess.theta),
                        prior_information);
  impl.icp.align(impl.aligned, guess);

  const Eigen::Matrix4f m = impl.icp.getFinalTransformation();
  result.iterations = impl.icp.iterations();
  using State = pcl::registration::DefaultConvergenceCriteria<float>::ConvergenceState;
  const State state = impl.icp.getConvergeCriteria()->getConvergenceState();
  if (!m.allFinite() || !impl.icp.hasConverged() ||
      state == State::CONVERGENCE_CRITERIA_NO_CORRESPONDENCES ||
      state == State::CONVERGENCE_CRITERIA_FAILURE_AFTER_MAX_ITERATIONS) {
    return result;
  }
  result.termination = state == State::CONVERGENCE_CRITERIA_ITERATIONS
                           ? IcpTermination::kBudgetExhausted
                           : IcpTermination::kConverged;
  result.transform = {m(0, 3) + impl.reference.x(), m(1, 3) + impl.reference.y(),
                      std::atan2(m(1, 0), m(0, 0))};

  // Quality of the final estimate, from the last iteration's correspondences (found one
  // step before convergence, which moved less than a millimetre): how much of the scan
  // lands on the map, and how well. Saves a pass of queries per scan.
  const double inlier_squared = impl.options.inlier_distance_m * impl.options.inlier_distance_m;
  std::size_t inliers = 0;
  double sum_squared = 0.0;
  for (const pcl::Correspondence& c : impl.icp.last_correspondences()) {
    if (c.distance > inlier_squared) continue;
    ++inliers;
    const Point& p = impl.aligned[c.index_query];
    const Point& q = (*impl.target)[c.index_match];
    const double along_normal = q.normal_x * (p.x - q.x) + q.normal_y * (p.y - q.y);
    // A target point without a normal counts with its point distance.
    sum_squared +=
        q.normal_x == 0.0f && q.normal_y == 0.0f ? c.distance : along_normal * along_normal;
  }
  result.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(source.size());
  result.inlier_rms_m = inliers > 0 ? std::sqrt(sum_squared / static_cast<double>(inliers)) : 0.0;
  return result;
}

}  // namespace sceam
