#include "sceam/simulation/path_repetition.hpp"

#include <gtest/gtest.h>

namespace sceam {
namespace {

TEST(PathRepetitionTest, AStraightLineNeverRepeats) {
  EXPECT_DOUBLE_EQ(PathRepetition({{0, 0}, {10, 0}}), 0.0);
}

TEST(PathRepetitionTest, OutAndBackRepeatsTheWayBack) {
  // 10 m out, 10 m back: the way back, but for the half metre after the turn, is old ground.
  const double share = PathRepetition({{0, 0}, {10, 0}, {0, 0}});
  EXPECT_NEAR(share, 0.475, 0.01);
}

TEST(PathRepetitionTest, ParallelLanesOneMetreApartDoNotRepeat) {
  EXPECT_DOUBLE_EQ(PathRepetition({{0, 0}, {10, 0}, {10, 1}, {0, 1}}), 0.0);
}

TEST(PathRepetitionTest, ResamplingKeepsTheEndsAndTheSpacing) {
  const std::vector<Point2> samples = ResamplePath({{0, 0}, {0.25, 0}, {0.25, 0.3}}, 0.1);
  ASSERT_EQ(samples.size(), 7u);  // 0, .1, .2, then .05, .15, .25 up, and the end
  EXPECT_NEAR((samples[3] - Point2(0.25, 0.05)).norm(), 0.0, 1e-12);
  EXPECT_EQ(samples.back(), Point2(0.25, 0.3));
}

}  // namespace
}  // namespace sceam
