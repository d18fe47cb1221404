#include "sceam/scan_matching/scan_matcher.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "../scan/synthetic_world.hpp"

namespace sceam {
namespace {

class ScanMatcherTest : public ::testing::Test {
 protected:
  std::vector<Point2> PointsFrom(const Pose2& pose) {
    return ScanPoints(testing::CastScan(world_, pose, testing::ScanSpec{}, noise_));
  }

  MultiPolygon world_ = testing::HouseFreeSpace();
  SeededGaussian noise_{21};
};

TEST_F(ScanMatcherTest, FirstScanHasNothingToMatch) {
  ScanMatcher matcher;
  const Pose2 pose{2.0, 2.0, 0.3};
  const MatchResult result = matcher.Match(PointsFrom(pose), pose);
  EXPECT_EQ(result.status, MatchStatus::kFirstScan);
  EXPECT_DOUBLE_EQ(result.pose.x, pose.x);
}

TEST_F(ScanMatcherTest, CorrectsAPriorThatIsSlightlyOff) {
  ScanMatcher matcher;
  const Pose2 first{2.0, 2.0, 0.3};
  matcher.Insert(PointsFrom(first), first);
  const Pose2 truth{2.3, 2.1, 0.35};
  const Pose2 prior{2.36, 2.05, 0.33};
  const MatchResult result = matcher.Match(PointsFrom(truth), prior);
  ASSERT_EQ(result.status, MatchStatus::kMatched);
  EXPECT_NEAR(result.pose.x, truth.x, 0.01);
  EXPECT_NEAR(result.pose.y, truth.y, 0.01);
  EXPECT_NEAR(result.pose.theta, truth.theta, 0.005);
}

TEST_F(ScanMatcherTest, FallsBackToThePriorOnImplausibleCorrections) {
  ScanMatcherOptions options;
  options.max_correction_m = 0.05;
  ScanMatcher matcher(options);
  const Pose2 first{2.0, 2.0, 0.3};
  matcher.Insert(PointsFrom(first), first);
  const Pose2 prior{2.15, 2.0, 0.3};  // the scan was taken at `first`
  const MatchResult result = matcher.Match(PointsFrom(first), prior);
  EXPECT_EQ(result.status, MatchStatus::kRejectedCorrection);
  EXPECT_DOUBLE_EQ(result.pose.x, prior.x);
  EXPECT_TRUE(IsRejected(result.status));
}

TEST_F(ScanMatcherTest, RejectsScansThatDoNotFitTheMap) {
  ScanMatcher matcher;
  const Pose2 first{2.0, 2.0, 0.0};
  matcher.Insert(PointsFrom(first), first);
  // A scan from the right-hand room, claimed to be taken in the left one.
  const MatchResult result = matcher.Match(PointsFrom({10.5, 6.5, 2.0}), first);
  EXPECT_TRUE(result.status == MatchStatus::kRejectedFitness ||
              result.status == MatchStatus::kRejectedCorrection ||
              result.status == MatchStatus::kNotConverged)
      << ToString(result.status);
  EXPECT_DOUBLE_EQ(result.pose.x, first.x);
}

TEST_F(ScanMatcherTest, NeedsEnoughPoints) {
  ScanMatcher matcher;
  const Pose2 first{2.0, 2.0, 0.0};
  matcher.Insert(PointsFrom(first), first);
  const std::vector<Point2> few{{1.0, 0.0}, {1.0, 0.5}, {1.0, 1.0}};
  EXPECT_EQ(matcher.Match(few, first).status, MatchStatus::kTooFewPoints);
}

TEST_F(ScanMatcherTest, KeyframesNeedMotionAndRevisitsAddLittle) {
  ScanMatcher matcher;
  for (int i = 0; i < 6; ++i) {
    const Pose2 pose{1.0 + 0.5 * i, 2.0, 0.0};
    matcher.Insert(PointsFrom(pose), pose);
  }
  EXPECT_EQ(matcher.keyframe_count(), 6u);
  // Too little motion: not a keyframe.
  matcher.Insert(PointsFrom({3.55, 2.0, 0.0}), {3.55, 2.0, 0.0});
  EXPECT_EQ(matcher.keyframe_count(), 6u);
  // The first view of a cell keeps it: driving the same stretch again adds few points.
  const std::size_t points = matcher.point_map().size();
  for (int i = 5; i >= 0; --i) {
    const Pose2 pose{1.0 + 0.5 * i, 2.0, std::numbers::pi};
    matcher.Insert(PointsFrom(pose), pose);
  }
  EXPECT_LT(matcher.point_map().size(), points * 3 / 2);
}

}  // namespace
}  // namespace sceam
