#include "sceam/mapping/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sceam {
namespace {

class TrajectoryTest : public ::testing::Test {};

TEST_F(TrajectoryTest, SamplesNodesEveryTauAlongThePath) {
  Trajectory trajectory(TrajectoryOptions{.node_spacing_m = 0.25});
  trajectory.Append(0.0, {0.0, 0.0, 0.0}, MatchStatus::kFirstScan);
  trajectory.Append(1.0, {0.1, 0.0, 0.0}, MatchStatus::kMatched);
  trajectory.Append(2.0, {1.0, 0.0, 0.0}, MatchStatus::kMatched);  // a long step
  trajectory.Append(3.0, {1.0, 0.55, 1.0}, MatchStatus::kRejectedFitness);
  EXPECT_NEAR(trajectory.LengthM(), 1.55, 1e-12);
  ASSERT_EQ(trajectory.poses().size(), 4u);
  EXPECT_EQ(trajectory.poses()[3].status, MatchStatus::kRejectedFitness);
  const std::vector<Point2>& nodes = trajectory.nodes();
  ASSERT_EQ(nodes.size(), 7u);  // at 0, 0.25, ..., 1.5 m of path
  EXPECT_NEAR(nodes[1].x(), 0.25, 1e-12);
  EXPECT_NEAR(nodes[4].x(), 1.0, 1e-12);
  EXPECT_NEAR(nodes[6].y(), 0.5, 1e-12);
}

TEST_F(TrajectoryTest, StandingStillAddsNoNodes) {
  Trajectory trajectory;
  for (int i = 0; i < 10; ++i) trajectory.Append(i, {1.0, 2.0, 0.1 * i}, MatchStatus::kMatched);
  EXPECT_EQ(trajectory.nodes().size(), 1u);
  EXPECT_DOUBLE_EQ(trajectory.LengthM(), 0.0);
}

TEST_F(TrajectoryTest, DrivingTheSameLoopAgainAddsNoNodes) {
  Trajectory trajectory;  // tau 0.1 m
  const auto drive_square = [&](double start_s) {
    for (int i = 0; i < 40; ++i) {
      const double t = i / 10.0;  // 1 m sides at 0.1 m a step
      const Pose2 pose = t < 1   ? Pose2{t, 0.0, 0.0}
                         : t < 2 ? Pose2{1.0, t - 1, 0.0}
                         : t < 3 ? Pose2{3 - t, 1.0, 0.0}
                                 : Pose2{0.0, 4 - t, 0.0};
      trajectory.Append(start_s + i, pose, MatchStatus::kMatched);
    }
  };
  drive_square(0.0);
  const std::size_t first_lap = trajectory.nodes().size();
  EXPECT_GE(first_lap, 39u);  // one a 0.1 m of its 3.9 m
  for (int lap = 1; lap < 10; ++lap) drive_square(40.0 * lap);
  const std::size_t ten_laps = trajectory.nodes().size();
  EXPECT_LE(ten_laps, 2 * first_lap);  // a lap may fall between the first one's nodes
  for (int lap = 10; lap < 20; ++lap) drive_square(40.0 * lap);
  EXPECT_EQ(trajectory.nodes().size(), ten_laps);
  EXPECT_NEAR(trajectory.LengthM(), 80.0 - 0.1, 1e-9);  // from the first pose on
}

TEST_F(TrajectoryTest, ForgottenPosesStillCountAndTheLastIsKept) {
  Trajectory trajectory;
  for (int i = 0; i < 1000; ++i) {
    trajectory.Append(i, {0.01 * i, 0.0, 0.0}, MatchStatus::kMatched);
    trajectory.KeepRecentPoses(8);
    ASSERT_GE(trajectory.poses().size(), std::min<std::size_t>(i + 1, 8));
    ASSERT_LT(trajectory.poses().size(), 16u);
    ASSERT_DOUBLE_EQ(trajectory.poses().back().stamp_s, i);
  }
  EXPECT_EQ(trajectory.pose_count(), 1000u);
  EXPECT_NEAR(trajectory.LengthM(), 9.99, 1e-9);
}

TEST_F(TrajectoryTest, RmsPositionError) {
  const std::vector<Pose2> truth{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Pose2> estimate{{0, 0, 0.5}, {1, 0.3, 0}, {2, -0.4, 0}};
  EXPECT_NEAR(RmsPositionError(estimate, truth), std::sqrt((0.09 + 0.16) / 3.0), 1e-12);
}

}  // namespace
}  // namespace sceam
