#include "sceam/scan_matching/icp_scan_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "../scan/synthetic_world.hpp"

namespace sceam {
namespace {

class IcpScanMatcherTest : public ::testing::Test {
 protected:
  // Points every 2 cm along the house's walls, and the walls' normals.
  static std::vector<Point2> WallPoints(const Point2& offset = {0.0, 0.0},
                                        std::vector<Point2>* normals = nullptr) {
    std::vector<Point2> points;
    ForEachEdge(testing::HouseFreeSpace(), [&](const Point2& a, const Point2& b) {
      const int steps = static_cast<int>((b - a).norm() / 0.02);
      const Point2 direction = (b - a).normalized();
      for (int i = 0; i < steps; ++i) {
        points.push_back(offset + a + (b - a) * (double(i) / steps));
        if (normals) normals->emplace_back(-direction.y(), direction.x());
      }
    });
    return points;
  }
};

TEST_F(IcpScanMatcherTest, RecoversKnownTransforms) {
  std::vector<Point2> normals;
  const std::vector<Point2> target = WallPoints({0.0, 0.0}, &normals);
  IcpScanMatcher icp;
  icp.SetTarget(target, normals);
  ASSERT_TRUE(icp.HasTarget());
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> shift(-0.2, 0.2), turn(-0.08, 0.08);
  SeededGaussian noise(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose2 truth{shift(engine), shift(engine), turn(engine)};
    // The source is the target seen from `truth`: source = truth^-1 * target, subsampled.
    std::vector<Point2> source;
    const Pose2 inverse = truth.Inverse();
    for (std::size_t i = trial; i < target.size(); i += 7) {
      source.push_back(inverse * target[i] + Point2(noise.Sample(0.005), noise.Sample(0.005)));
    }
    const IcpResult result = icp.Align(source, {}, Pose2{});
    ASSERT_NE(result.termination, IcpTermination::kFailed);
    EXPECT_NEAR(result.transform.x, truth.x, 0.01) << "trial " << trial;
    EXPECT_NEAR(result.transform.y, truth.y, 0.01) << "trial " << trial;
    EXPECT_NEAR(result.transform.theta, truth.theta, 0.003) << "trial " << trial;
    EXPECT_GT(result.inlier_fraction, 0.95);
    EXPECT_LT(result.inlier_rms_m, 0.01);
    EXPECT_GT(result.iterations, 0);
  }
}

TEST_F(IcpScanMatcherTest, KeepsMillimetresFarFromTheOrigin) {
  // MIT's log runs 600 m from its origin, where a float has 60 micrometre steps.
  const Point2 offset(600.0, -30.0);
  std::vector<Point2> normals;
  const std::vector<Point2> target = WallPoints(offset, &normals);
  IcpScanMatcher icp;
  icp.SetTarget(target, normals);
  const Pose2 truth{offset.x() + 0.05, offset.y() - 0.03, 0.02};
  // Target points p expressed in the frame `truth`, after moving the house to the origin.
  std::vector<Point2> source;
  const Pose2 seen_from = truth;
  for (std::size_t i = 0; i < target.size(); i += 5)
    source.push_back(seen_from.Inverse() * target[i]);
  // Each source point maps back onto its target point under `truth`, up to the offset move.
  const Pose2 guess{offset.x(), offset.y(), 0.0};
  const IcpResult result = icp.Align(source, {}, guess);
  ASSERT_NE(result.termination, IcpTermination::kFailed);
  EXPECT_NEAR(result.transform.x, truth.x, 0.002);
  EXPECT_NEAR(result.transform.y, truth.y, 0.002);
  EXPECT_NEAR(result.transform.theta, truth.theta, 0.0005);
}

TEST_F(IcpScanMatcherTest, FailsWithoutTargetOrCorrespondences) {
  IcpScanMatcher icp;
  std::vector<Point2> normals;
  const std::vector<Point2> source = WallPoints({0.0, 0.0}, &normals);
  EXPECT_EQ(icp.Align(source, {}, Pose2{}).termination, IcpTermination::kFailed);
  icp.SetTarget(source, normals);
  // Everything 50 m away: no correspondence within 0.5 m.
  const IcpResult result = icp.Align(source, {}, Pose2{50.0, 0.0, 0.0});
  EXPECT_EQ(result.termination, IcpTermination::kFailed);
  EXPECT_DOUBLE_EQ(result.transform.x, 50.0);
}

}  // namespace
}  // namespace sceam
