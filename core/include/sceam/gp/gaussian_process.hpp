#pragma once

#include <Eigen/Core>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/gp/gp_options.hpp"
#include "sceam/gp/mesh.hpp"

namespace sceam {

// The covariance of two points at squared distance r², for the configured kernel
// (Rasmussen & Williams 2006, eq. 4.14 for Matérn ν = 5/2, eq. 2.31 for RBF).
double KernelValue(const GpOptions& options, double squared_distance);

// Exact GP regression with fixed hyperparameters and a zero prior mean (Rasmussen &
// Williams, Algorithm 2.1): Cholesky of K + σn² I, α = K⁻¹ y, mean k*ᵀα, variance
// k** − vᵀv with v = L⁻¹ k*.
class GaussianProcess {
 public:
  explicit GaussianProcess(const GpOptions& options) : options_(options) {}

  // False when K + σn² I is not positive definite (duplicate points with no noise).
  bool Fit(const std::vector<Point2>& points, const Eigen::VectorXd& targets);

  double PredictMean(const Point2& point) const;
  double PredictVariance(const Point2& point) const;

  // Mean (and variance, when `variance` is given) at every cell of the grid. The mean
  // is what peak detection needs and costs O(n · cells); the variance costs O(n² · cells).
  void PredictOnGrid(const MeshGrid& grid, MeshValues& mean, MeshValues* variance) const;

  int training_size() const { return static_cast<int>(x_.size()); }

 private:
  GpOptions options_;
  std::vector<double> x_;  // training points, one array per coordinate for the SIMD loops
  std::vector<double> y_;
  Eigen::VectorXd alpha_;
  Eigen::MatrixXd cholesky_lower_;  // L in the lower triangle; the upper is scratch
};

}  // namespace sceam
