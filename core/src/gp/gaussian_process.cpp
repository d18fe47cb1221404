#include "sceam/gp/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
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
  // Factorised in place: every n x n copy costs page faults as well as time. Only the
  // lower triangle is filled; the factorisation and every solve read nothing else.
  cholesky_lower_.resize(n, n);
  for (int j = 0; j < n; ++j) {
    detail::KernelValues(options_, x_[j], y_[j], x_.data() + j, y_.data() + j, n - j,
                         &cholesky_lower_(j, j));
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

namespace {

// Terms whose kernel value is below this fraction of the signal variance are left out of
// the mean: the kernel is evaluated in single precision, so the rounding of the near terms
// is already a hundred times larger.
constexpr double kNegligibleKernel = 1e-9;

// Mesh cells summed against one shared set of nearby training points.
constexpr int kTileColumns = 32;
constexpr int kTileRows = 8;

// The distance beyond which the kernel stays below kNegligibleKernel (it falls
// monotonically), to a millimetre.
double NegligibleBeyond(const GpOptions& options) {
  const double negligible = kNegligibleKernel * options.signal_variance;
  double low = 0.0, high = options.length_scale_m;
  while (KernelValue(options, high * high) > negligible) high *= 2.0;
  while (high - low > 1e-3) {
    const double middle = 0.5 * (low + high);
    (KernelValue(options, middle * middle) > negligible ? low : high) = middle;
  }
  return high;
}

}  // namespace

void GaussianProcess::PredictOnGrid(const MeshGrid& grid, MeshValues& mean,
                                    MeshValues* variance) const {
  mean.resize(grid.height, grid.width);
  // Single-precision coordinates relative to the grid's corner keep millimetres even
  // for maps kilometres from the origin.
  const Point2 origin = grid.box.min;
  std::vector<float> cell_x(grid.width);
  for (int col = 0; col < grid.width; ++col)
    cell_x[col] = static_cast<float>(grid.X(col) - origin.x());
  // Tile by tile, over the training points that matter there: on an office floor most
  // are farther than the kernel reaches. Points keep their order, so a tile that every
  // point reaches sums exactly as one pass over all of them would.
  const double reach = NegligibleBeyond(options_);
  detail::WeightedPoints nearby;
  std::vector<double> sums(kTileColumns);
  for (int row0 = 0; row0 < grid.height; row0 += kTileRows) {
    const int row1 = std::min(row0 + kTileRows, grid.height) - 1;
    for (int col0 = 0; col0 < grid.width; col0 += kTileColumns) {
      const int col1 = std::min(col0 + kTileColumns, grid.width) - 1;
      const double min_x = grid.X(col0) - reach, max_x = grid.X(col1) + reach;
      const double min_y = grid.Y(row0) - reach, max_y = grid.Y(row1) + reach;
      nearby.x.clear();
      nearby.y.clear();
      nearby.weight.clear();
      for (std::size_t i = 0; i < x_.size(); ++i) {
        if (x_[i] < min_x || x_[i] > max_x || y_[i] < min_y || y_[i] > max_y) continue;
        nearby.x.push_back(static_cast<float>(x_[i] - origin.x()));
        nearby.y.push_back(static_cast<float>(y_[i] - origin.y()));
        nearby.weight.push_back(alpha_[static_cast<Eigen::Index>(i)] * options_.signal_variance);
      }
      const int count = col1 - col0 + 1;
      for (int row = row0; row <= row1; ++row) {
        detail::KernelSumsAlongRow(options_, nearby, cell_x.data() + col0, count,
                                   static_cast<float>(grid.Y(row) - origin.y()), sums.data());
        for (int col = 0; col < count; ++col) mean(row, col0 + col) = static_cast<float>(sums[col]);
      }
    }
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
