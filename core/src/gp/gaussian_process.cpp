#include "sceam/gp/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "kernel_sums.hpp"

namespace sceam {
namespace {

// Column j of K(X, X) below the diagonal, vectorised by Eigen over i.
Eigen::ArrayXd KernelColumn(const GpOptions& options, const Eigen::Matrix2Xd& points,
                            Eigen::Index j) {
  const Eigen::ArrayXd squared = (points.row(0).array() - points(0, j)).square() +
                                 (points.row(1).array() - points(1, j)).square();
  if (options.kernel == KernelType::kMatern52) {
    const Eigen::ArrayXd s = squared.sqrt() * (std::sqrt(5.0) / options.length_scale_m);
    return options.signal_variance * (1.0 + s + s.square() / 3.0) * (-s).exp();
  }
  return options.signal_variance *
         (squared * (-0.5 / (options.length_scale_m * options.length_scale_m))).exp();
}

}  // namespace

double KernelValue(const GpOptions& options, double squared_distance) {
  const double r = std::sqrt(squared_distance) / options.length_scale_m;
  switch (options.kernel) {
    case KernelType::kMatern52: {
      const double s = std::sqrt(5.0) * r;
      return options.signal_variance * (1.0 + s + s * s / 3.0) * std::exp(-s);
    }
    case KernelType::kRbf:
      return options.signal_variance * std::exp(-0.5 * r * r);
  }
  return 0.0;
}

bool GaussianProcess::Fit(const std::vector<Point2>& points, const Eigen::VectorXd& targets) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  points_.resize(2, n);
  for (Eigen::Index i = 0; i < n; ++i) points_.col(i) = points[i];
  Eigen::MatrixXd covariance(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    covariance.col(j) = KernelColumn(options_, points_, j).matrix();
    covariance(j, j) += options_.noise_variance;
  }
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> cholesky(covariance);
  if (cholesky.info() != Eigen::Success) return false;
  cholesky_lower_ = cholesky.matrixL();
  alpha_ = cholesky.solve(targets);
  return true;
}

double GaussianProcess::PredictMean(const Point2& point) const {
  double mean = 0.0;
  for (Eigen::Index i = 0; i < points_.cols(); ++i) {
    mean += alpha_[i] * KernelValue(options_, (points_.col(i) - point).squaredNorm());
  }
  return mean;
}

double GaussianProcess::PredictVariance(const Point2& point) const {
  Eigen::VectorXd cross(points_.cols());
  for (Eigen::Index i = 0; i < points_.cols(); ++i) {
    cross[i] = KernelValue(options_, (points_.col(i) - point).squaredNorm());
  }
  cholesky_lower_.triangularView<Eigen::Lower>().solveInPlace(cross);
  return KernelValue(options_, 0.0) - cross.squaredNorm();
}

void GaussianProcess::PredictOnGrid(const MeshGrid& grid, MeshValues& mean,
                                    MeshValues* variance) const {
  mean.resize(grid.height, grid.width);
  // Single-precision coordinates relative to the grid's corner keep millimetres even
  // for maps kilometres from the origin.
  const Point2 origin = grid.box.min;
  detail::WeightedPoints weighted;
  for (Eigen::Index i = 0; i < points_.cols(); ++i) {
    weighted.x.push_back(static_cast<float>(points_(0, i) - origin.x()));
    weighted.y.push_back(static_cast<float>(points_(1, i) - origin.y()));
    weighted.weight.push_back(alpha_[i] * options_.signal_variance);
  }
  std::vector<float> cell_x(grid.width);
  for (int col = 0; col < grid.width; ++col) cell_x[col] = static_cast<float>(grid.X(col) - origin.x());
  std::vector<double> sums(grid.width);
  for (int row = 0; row < grid.height; ++row) {
    detail::KernelSumsAlongRow(options_, weighted, cell_x.data(), grid.width,
                               static_cast<float>(grid.Y(row) - origin.y()), sums.data());
    for (int col = 0; col < grid.width; ++col) mean(row, col) = static_cast<float>(sums[col]);
  }
  Eigen::ArrayXd xs(grid.width);
  for (int col = 0; col < grid.width; ++col) xs[col] = grid.X(col);
  if (variance == nullptr) return;
  variance->resize(grid.height, grid.width);
  const Eigen::Index n = points_.cols();
  Eigen::MatrixXd cross(n, grid.width);
  for (int r = 0; r < grid.height; ++r) {
    const double y = grid.Y(r);
    for (int col = 0; col < grid.width; ++col) {
      const Point2 cell(xs[col], y);
      for (Eigen::Index i = 0; i < n; ++i) {
        cross(i, col) = KernelValue(options_, (points_.col(i) - cell).squaredNorm());
      }
    }
    cholesky_lower_.triangularView<Eigen::Lower>().solveInPlace(cross);
    const double prior = KernelValue(options_, 0.0);
    variance->row(r) = (prior - cross.colwise().squaredNorm().array()).max(0.0).cast<float>();
  }
}

}  // namespace sceam
