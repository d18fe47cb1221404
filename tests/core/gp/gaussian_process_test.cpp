#include "sceam/gp/gaussian_process.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace sceam {
namespace {

// The textbook posterior by dense inverse: mean k*ᵀ (K + σn² I)⁻¹ y, variance
// k** − k*ᵀ (K + σn² I)⁻¹ k*.
struct DirectSolve {
  GpOptions options;
  std::vector<Point2> points;
  Eigen::MatrixXd inverse;
  Eigen::VectorXd targets;

  DirectSolve(const GpOptions& gp, const std::vector<Point2>& x, const Eigen::VectorXd& y)
      : options(gp), points(x), targets(y) {
    const int n = static_cast<int>(x.size());
    Eigen::MatrixXd covariance(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) covariance(i, j) = KernelValue(gp, (x[i] - x[j]).squaredNorm());
    }
    covariance.diagonal().array() += gp.noise_variance;
    inverse = covariance.inverse();
  }
  Eigen::VectorXd Cross(const Point2& p) const {
    Eigen::VectorXd k(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      k[i] = KernelValue(options, (points[i] - p).squaredNorm());
    return k;
  }
  double Mean(const Point2& p) const { return Cross(p).dot(inverse * targets); }
  double Variance(const Point2& p) const {
    const Eigen::VectorXd k = Cross(p);
    return KernelValue(options, 0.0) - k.dot(inverse * k);
  }
};

class GaussianProcessTest : public ::testing::TestWithParam<KernelType> {
 protected:
  void SetUp() override {
    std::mt19937_64 generator(5);
    std::uniform_real_distribution<double> coordinate(0.0, 6.0);
    for (int i = 0; i < 40; ++i) points_.emplace_back(coordinate(generator), coordinate(generator));
    targets_.resize(40);
    for (int i = 0; i < 40; ++i) targets_[i] = std::sin(points_[i].x()) + 0.3 * points_[i].y();
    options_.kernel = GetParam();
    options_.length_scale_m = 1.5;
    options_.signal_variance = 1.3;
    options_.noise_variance = 1e-3;
  }
  GpOptions options_;
  std::vector<Point2> points_;
  Eigen::VectorXd targets_;
};

TEST_P(GaussianProcessTest, MeshMatchesDirectSolve) {
  GaussianProcess process(options_);
  ASSERT_TRUE(process.Fit(points_, targets_));
  const DirectSolve direct(options_, points_, targets_);
  const MeshGrid grid{BoundingBox{{-1, -0.5}, {7, 6.5}}, 13, 9};
  MeshValues mean;
  MeshValues variance;
  process.PredictOnGrid(grid, mean, &variance);
  ASSERT_EQ(mean.rows(), 9);
  ASSERT_EQ(mean.cols(), 13);
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const Point2 cell = grid.CellCenter(col, row);
      EXPECT_NEAR(mean(row, col), direct.Mean(cell), 1e-4);
      EXPECT_NEAR(variance(row, col), std::max(0.0, direct.Variance(cell)), 1e-4);
      EXPECT_NEAR(process.PredictMean(cell), direct.Mean(cell), 1e-8);
      EXPECT_NEAR(process.PredictVariance(cell), direct.Variance(cell), 1e-8);
    }
  }
}

// An office floor is many kernel lengths across, so the mesh sums only the training points
// near each tile; what it leaves out must not show.
TEST_P(GaussianProcessTest, AMeshFarWiderThanTheKernelMatchesTheFullSum) {
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> along(0.0, 120.0), across(0.0, 20.0);
  std::vector<Point2> points;
  Eigen::VectorXd targets(1500);
  for (int i = 0; i < 1500; ++i) {
    points.emplace_back(along(generator), across(generator));
    targets[i] = std::sin(points[i].x()) + std::cos(0.7 * points[i].y());
  }
  GpOptions options = options_;
  options.length_scale_m = 1.0;
  GaussianProcess process(options);
  ASSERT_TRUE(process.Fit(points, targets));
  const MeshGrid grid{BoundingBox{{-2, -2}, {122, 22}}, 249, 49};
  MeshValues mean;
  process.PredictOnGrid(grid, mean, nullptr);
  double worst = 0.0;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      worst = std::max(worst,
                       std::abs(mean(row, col) - process.PredictMean(grid.CellCenter(col, row))));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST_P(GaussianProcessTest, NearlyInterpolatesTrainingTargets) {
  GaussianProcess process(options_);
  ASSERT_TRUE(process.Fit(points_, targets_));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    EXPECT_NEAR(process.PredictMean(points_[i]), targets_[i], 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, GaussianProcessTest,
                         ::testing::Values(KernelType::kMatern52, KernelType::kRbf));

TEST(GaussianProcessKernelTest, KnownValues) {
  GpOptions matern{.kernel = KernelType::kMatern52, .length_scale_m = 2.0};
  // r = 2 m = one length scale: (1 + √5 + 5/3) e^{−√5}
  EXPECT_NEAR(KernelValue(matern, 4.0),
              (1 + std::sqrt(5.0) + 5.0 / 3.0) * std::exp(-std::sqrt(5.0)), 1e-15);
  EXPECT_DOUBLE_EQ(KernelValue(matern, 0.0), 1.0);
  GpOptions rbf{.kernel = KernelType::kRbf, .length_scale_m = 2.0, .signal_variance = 2.0};
  EXPECT_NEAR(KernelValue(rbf, 4.0), 2.0 * std::exp(-0.5), 1e-15);
}

TEST(GaussianProcessFitTest, DuplicatePointsWithoutNoiseFail) {
  GaussianProcess process(GpOptions{.noise_variance = 0.0});
  EXPECT_FALSE(process.Fit({{1, 1}, {1, 1}}, Eigen::Vector2d(0.0, 1.0)));
}

}  // namespace
}  // namespace sceam
