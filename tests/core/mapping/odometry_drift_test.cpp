#include "sceam/mapping/odometry_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sceam {
namespace {

class OdometryDriftTest : public ::testing::Test {
 protected:
  static std::vector<Pose2> Straight(int steps, double step_m) {
    std::vector<Pose2> poses;
    for (int i = 0; i <= steps; ++i) poses.push_back({i * step_m, 0.0, 0.0});
    return poses;
  }
};

TEST_F(OdometryDriftTest, SameSeedSameDrift) {
  OdometryDrift a(OdometryDriftOptions{.seed = 4}), b(OdometryDriftOptions{.seed = 4});
  OdometryDrift c(OdometryDriftOptions{.seed = 5});
  bool differs = false;
  for (const Pose2& pose : Straight(50, 0.1)) {
    const Pose2 pa = a.Apply(pose), pb = b.Apply(pose), pc = c.Apply(pose);
    EXPECT_EQ(pa.x, pb.x);
    EXPECT_EQ(pa.theta, pb.theta);
    differs |= pa.x != pc.x;
  }
  EXPECT_TRUE(differs);
}

TEST_F(OdometryDriftTest, StartsAtTheTruePoseAndStandsStillWithoutNoise) {
  OdometryDrift drift;
  const Pose2 start{3.0, -2.0, 1.0};
  const Pose2 first = drift.Apply(start);
  EXPECT_EQ(first.x, start.x);
  const Pose2 again = drift.Apply(start);  // no motion, no noise
  EXPECT_NEAR(again.x, start.x, 1e-12);
  EXPECT_NEAR(again.theta, start.theta, 1e-12);
}

TEST_F(OdometryDriftTest, NoiseScalesAsSpecified) {
  // Many independent single steps of 1 m: the spread along/across/heading is 5 %, 2.5 %
  // and 2 degrees.
  double along = 0, across = 0, heading = 0;
  constexpr int kSteps = 20'000;
  OdometryDrift drift(OdometryDriftOptions{.seed = 9});
  Pose2 last = drift.Apply({0, 0, 0});
  Pose2 truth{0, 0, 0};
  for (int i = 0; i < kSteps; ++i) {
    truth = truth * Pose2{1.0, 0.0, 0.0};
    const Pose2 drifted = drift.Apply(truth);
    const Pose2 step = Between(last, drifted);
    along += (step.x - 1.0) * (step.x - 1.0);
    across += step.y * step.y;
    heading += step.theta * step.theta;
    last = drifted;
  }
  EXPECT_NEAR(std::sqrt(along / kSteps), 0.05, 0.002);
  EXPECT_NEAR(std::sqrt(across / kSteps), 0.025, 0.001);
  EXPECT_NEAR(std::sqrt(heading / kSteps), 2.0 * std::numbers::pi / 180.0, 0.001);
}

}  // namespace
}  // namespace sceam
