#include "sceam/mapping/trajectory.hpp"

#include <gtest/gtest.h>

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

TEST_F(TrajectoryTest, RmsPositionError) {
  const std::vector<Pose2> truth{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Pose2> estimate{{0, 0, 0.5}, {1, 0.3, 0}, {2, -0.4, 0}};
  EXPECT_NEAR(RmsPositionError(estimate, truth), std::sqrt((0.09 + 0.16) / 3.0), 1e-12);
}

}  // namespace
}  // namespace sceam
