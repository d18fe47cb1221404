#include "sceam/simulation/differential_drive.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

TEST(DifferentialDriveTest, ClampsTheSpeedAndDrivesStraight) {
  const World world(testing::SquareRoom(10.0));
  DifferentialDrive drive(world, DriveOptions{}, {2.0, 5.0, 0.0});
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(drive.Step({2.0, 0.0}, 0.1));  // asks 2 m/s, gets 0.5
  EXPECT_NEAR(drive.pose().x, 2.5, 1e-9);
  EXPECT_NEAR(drive.pose().y, 5.0, 1e-9);
  EXPECT_NEAR(drive.distance_m(), 0.5, 1e-9);
}

TEST(DifferentialDriveTest, FollowsAnExactArc) {
  const World world(testing::SquareRoom(10.0));
  DifferentialDrive drive(world, DriveOptions{}, {5.0, 5.0, 0.0});
  // Half a circle of radius 0.5 m: 0.5 m/s and 1 rad/s for pi seconds.
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) drive.Step({0.5, 1.0}, std::numbers::pi / steps);
  EXPECT_NEAR(drive.pose().x, 5.0, 1e-9);
  EXPECT_NEAR(drive.pose().y, 6.0, 1e-9);
  EXPECT_NEAR(std::abs(drive.pose().theta), std::numbers::pi, 1e-9);
}

TEST(DifferentialDriveTest, AWallStopsTheRobotButItCanStillTurnAndBackAway) {
  const World world(testing::SquareRoom(4.0));
  DifferentialDrive drive(world, DriveOptions{}, {3.0, 2.0, 0.0});
  for (int i = 0; i < 40; ++i) drive.Step({0.5, 0.0}, 0.1);
  EXPECT_LE(drive.pose().x, 4.0 - 0.2 + 1e-9);
  EXPECT_GT(drive.pose().x, 3.7);
  EXPECT_GT(drive.bumps(), 0);
  const double stopped_x = drive.pose().x;
  EXPECT_FALSE(drive.Step({0.5, 1.0}, 0.1));
  EXPECT_NEAR(drive.pose().theta, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(drive.pose().x, stopped_x);
  EXPECT_TRUE(drive.Step({-0.5, 0.0}, 0.1));
  EXPECT_LT(drive.pose().x, stopped_x);
}

TEST(DifferentialDriveTest, OdometryDriftsReproduciblyFromTheTruePose) {
  const World world(testing::SquareRoom(10.0));
  auto drive_and_read = [&](std::uint64_t seed) {
    DriveOptions options;
    options.drift.seed = seed;
    DifferentialDrive drive(world, options, {2.0, 2.0, 0.0});
    Pose2 odometry;
    for (int i = 0; i < 100; ++i) {
      drive.Step({0.5, 0.1}, 0.1);
      odometry = drive.ReadOdometry();
    }
    return std::pair(drive.pose(), odometry);
  };
  const auto [truth, odometry] = drive_and_read(3);
  const auto [truth_again, odometry_again] = drive_and_read(3);
  const auto [truth_other, odometry_other] = drive_and_read(4);
  EXPECT_EQ(odometry.x, odometry_again.x);
  EXPECT_EQ(odometry.theta, odometry_again.theta);
  EXPECT_EQ(truth.x, truth_other.x);
  EXPECT_NE(odometry.x, odometry_other.x);
  const double error = (odometry.Translation() - truth.Translation()).norm();
  EXPECT_GT(error, 1e-4);
  EXPECT_LT(error, 1.0);  // 5 m driven at a few percent of drift
}

}  // namespace
}  // namespace sceam
