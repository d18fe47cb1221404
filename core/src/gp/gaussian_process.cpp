#include "sceam/gp/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "kernel_sums.hpp"

namespace sceam {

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
  const int n = static_cast<int>(points.size());
  x_.resize(n);
  y_.resize(n);
  for (int i = 0; i < n; ++i) {
    x_[i] = points[i].x();
    y_[i] = points[i].y();
  }
  // Factorised in place: every n x n copy costs page faults as well as time.
  cholesky_lower_.resize(n, n);
  for (int j = 0; j < n; ++j) {
    detail::KernelValues(options_, x_[j], y_[j], x_.data(), y_.data(), n, &cholesky_lower_(0, j));
    cholesky_lower_(j, j) += options_.noise_variance;
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> cholesky(cholesky_lower_);
  if (cholesky.info() != Eigen::Success) return false;
  alpha_ = cholesky.solve(targets);
  return true;
}

double GaussianProcess::PredictMean(const Point2& point) const {
  double mean = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    mean += alpha_[i] * KernelValue(options_, (Point2(x_[i], y_[i]) - point).squaredNorm());
  }
  return mean;
}

double GaussianProcess::PredictVariance(const Point2& point) const {
  Eigen::VectorXd cross(static_cast<Eigen::Index>(x_.size()));
  for (std::size_t i = 0; i < x_.size(); ++i) {
    cross[i] = KernelValue(options_, (Point2(x_[i], y_[i]) - point).squaredNorm());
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
  for (std::size_t i = 0; i < x_.size(); ++i) {
    weighted.x.push_back(static_cast<float>(x_[i] - origin.x()));
    weighted.y.push_back(static_cast<float>(y_[i] - origin.y()));
    weighted.weight.push_back(alpha_[static_cast<Eigen::Index>(i)] * options_.signal_variance);
  }
  std::vector<float> cell_x(grid.width);
  for (int col = 0; col < grid.width; ++col)
    cell_x[col] = static_cast<float>(grid.X(col) - origin.x());
  std::vector<double> sums(grid.width);
  for (int row = 0; row < grid.height; ++row) {
    detail::KernelSumsAlongRow(options_, weighted, cell_x.data(), grid.width,
                               static_cast<float>(grid.Y(row) - origin.y()), sums.data());
    for (int col = 0; col < grid.width; ++col) mean(row, col) = static_cast<float>(sums[col]);
  }
  if (variance == nullptr) return;

  // One mesh row at a time: v = L⁻¹ K(X, row), variance = k(0) − |v|² per cell.
  variance->resize(grid.height, grid.width);
  const Eigen::Index n = static_cast<Eigen::Index>(x_.size());
  std::vector<double> row_x(grid.width);
  for (int col = 0; col < grid.width; ++col) row_x[col] = grid.X(col);
  std::vector<double> row_y(grid.width);
  Eigen::MatrixXd cross_transposed(grid.width, n);
  const double prior = KernelValue(options_, 0.0);
  for (int row = 0; row < grid.height; ++row) {
    std::fill(row_y.begin(), row_y.end(), grid.Y(row));
    for (Eigen::Index i = 0; i < n; ++i) {
      detail::KernelValues(options_, x_[i], y_[i], row_x.data(), row_y.data(), grid.width,
                           &cross_transposed(0, i));
    }
    // Vᵀ = K(row, X) L⁻ᵀ, solved on the right so that no transposed copy is made.
    cholesky_lower_.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(
        cross_transposed);
    variance->row(row) = (prior - cross_transposed.rowwise().squaredNorm().array())
                             .max(0.0)
                             .cast<float>()
                             .transpose();
  }
}

}  // namespace sceam
