#include "sceam/tsp/held_karp.hpp"

#include <gtest/gtest.h>

#include "random_instances.hpp"

namespace sceam {
namespace {

TEST(HeldKarpTest, EqualsBruteForceUpToEightGoals) {
  for (int goals = 0; goals <= 8; ++goals) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const Eigen::MatrixXd distances = testing::RandomInstance(goals + 1, 100 * goals + seed);
      const OpenPath path = HeldKarpOpenPath(distances);
      ASSERT_TRUE(IsOpenPathOrder(path.order, goals + 1)) << goals << " goals, seed " << seed;
      EXPECT_NEAR(path.length, OpenPathLength(distances, path.order), 1e-9);
      EXPECT_NEAR(path.length, testing::BruteForceOpenPath(distances), 1e-9)
          << goals << " goals, seed " << seed;
    }
  }
}

TEST(HeldKarpTest, StartsAtTheRobotAndDoesNotReturn) {
  // Goals on a line at 1, 2, 3 m with the robot at 0: the open path runs outwards, while a
  // closed tour would be indifferent to the direction.
  Eigen::MatrixXd distances(4, 4);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) distances(i, j) = std::abs(i - j);
  }
  const OpenPath path = HeldKarpOpenPath(distances);
  EXPECT_EQ(path.order, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(path.length, 3.0);
}

TEST(HeldKarpTest, HandlesTwelveGoals) {
  const Eigen::MatrixXd distances = testing::RandomInstance(13, 7);
  const OpenPath path = HeldKarpOpenPath(distances);
  EXPECT_TRUE(IsOpenPathOrder(path.order, 13));
  EXPECT_NEAR(path.length, OpenPathLength(distances, path.order), 1e-9);
}

}  // namespace
}  // namespace sceam
