#include "sceam/simulation/navigator.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "sceam/grid/grid_raster.hpp"
#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

struct Outcome {
  NavigationStatus status;
  double time_s = 0.0;
  Pose2 pose;
};

// Drives a noiseless robot with the plan itself as its map, until a verdict.
Outcome Navigate(const MultiPolygon& plan, const Pose2& start, const Point2& goal,
                 std::optional<double> arrival_radius_m = std::nullopt,
                 const NavigatorOptions& options = {}) {
  const World world(plan);
  const PlanningGrid map = RasterizeFloorPlan(plan, 0.05);
  const DriveOptions drive_options;
  DifferentialDrive drive(world, drive_options, start);
  Navigator navigator(options, drive_options);
  navigator.SetGoal(goal, {}, start.Translation(), 0.0, arrival_radius_m);
  for (double t = 0.0; t < 200.0; t += 0.1) {
    if (navigator.WantsMap(t)) navigator.UpdateMap(map, drive.pose(), t);
    const NavigationStatus status = navigator.Update(drive.pose(), t);
    if (status.state != NavigationState::kActive) return {status, t, drive.pose()};
    drive.Step(status.command, 0.1);
  }
  return {};
}

TEST(NavigatorTest, ReachesAGoalInTheOtherRoomThroughTheDoor) {
  const Outcome outcome = Navigate(testing::TwoRoomPlan(), {1.0, 1.0, 0.0}, {7.0, 3.0});
  EXPECT_EQ(outcome.status.state, NavigationState::kReached);
  EXPECT_LT((outcome.pose.Translation() - Point2(7.0, 3.0)).norm(), 0.31);
  EXPECT_LT(outcome.time_s, 40.0);  // ~8 m at up to 0.5 m/s, with turns
}

TEST(NavigatorTest, ADoorNarrowerThanTheRobotFailsWithAReason) {
  const Outcome outcome = Navigate(testing::TwoRoomPlan(0.3), {1.0, 1.0, 0.0}, {7.0, 3.0});
  ASSERT_EQ(outcome.status.state, NavigationState::kFailed);
  EXPECT_NE(outcome.status.reason.find("no path"), std::string::npos) << outcome.status.reason;
  EXPECT_LT(outcome.time_s, 1.0);

  // With the squeeze tried too, the reason tells both clearances it failed with.
  NavigatorOptions squeeze;
  squeeze.planning.squeeze_radius_m = 0.2;
  const Outcome squeezed =
      Navigate(testing::TwoRoomPlan(0.3), {1.0, 1.0, 0.0}, {7.0, 3.0}, std::nullopt, squeeze);
  ASSERT_EQ(squeezed.status.state, NavigationState::kFailed);
  EXPECT_NE(squeezed.status.reason.find("inflated by 0.25 m"), std::string::npos)
      << squeezed.status.reason;
  EXPECT_NE(squeezed.status.reason.find("squeezed: no path to the goal on the robot's map "
                                        "inflated by 0.2 m"),
            std::string::npos)
      << squeezed.status.reason;
}

// A 0.55 m door, about 0.45 m free on the map (cells the wall touches are occupied): shut
// by the robot's 0.25 m radius, open to its 0.2 m squeeze, wide enough for its 0.4 m body.
TEST(NavigatorTest, ADoorNarrowerThanTheMarginButNotTheBodyIsSqueezedThrough) {
  NavigatorOptions squeeze;
  squeeze.planning.squeeze_radius_m = 0.2;
  const Outcome squeezed =
      Navigate(testing::TwoRoomPlan(0.55), {1.0, 1.0, 0.0}, {7.0, 3.0}, std::nullopt, squeeze);
  EXPECT_EQ(squeezed.status.state, NavigationState::kReached) << squeezed.status.reason;

  const Outcome kept_out = Navigate(testing::TwoRoomPlan(0.55), {1.0, 1.0, 0.0}, {7.0, 3.0});
  ASSERT_EQ(kept_out.status.state, NavigationState::kFailed);
  EXPECT_NE(kept_out.status.reason.find("inflated by 0.25 m"), std::string::npos)
      << kept_out.status.reason;
}

TEST(NavigatorTest, AGoalSetBesideTheRobotIsApproachedCloser) {
  const Outcome outcome = Navigate(testing::TwoRoomPlan(), {1.0, 1.0, 0.0}, {1.25, 1.0});
  EXPECT_EQ(outcome.status.state, NavigationState::kReached);
  EXPECT_LT((outcome.pose.Translation() - Point2(1.25, 1.0)).norm(), 0.11);
  EXPECT_GT(outcome.time_s, 0.0);
}

TEST(NavigatorTest, AViewpointIsReachedWithinThePlansArrivalRadius) {
  const Outcome outcome = Navigate(testing::TwoRoomPlan(), {1.0, 1.0, 0.0}, {3.5, 1.0}, 1.0);
  EXPECT_EQ(outcome.status.state, NavigationState::kReached);
  const double left = (outcome.pose.Translation() - Point2(3.5, 1.0)).norm();
  EXPECT_LE(left, 1.0);
  EXPECT_GT(left, 0.6);  // it stopped at the radius, not at the goal's 0.3 m default
}

TEST(NavigatorTest, AReachedGoalMovedFurtherOnIsSetOutForAgain) {
  const World world(testing::TwoRoomPlan());
  const PlanningGrid map = RasterizeFloorPlan(testing::TwoRoomPlan(), 0.05);
  const DriveOptions drive_options;
  DifferentialDrive drive(world, drive_options, {1.0, 1.0, 0.0});
  Navigator navigator(NavigatorOptions{}, drive_options);
  navigator.SetGoal({2.5, 1.0}, {}, {1.0, 1.0}, 0.0, 1.0);
  auto drive_until_verdict = [&](double from_s) {
    for (double t = from_s; t < from_s + 60.0; t += 0.1) {
      if (navigator.WantsMap(t)) navigator.UpdateMap(map, drive.pose(), t);
      const NavigationStatus status = navigator.Update(drive.pose(), t);
      if (status.state != NavigationState::kActive) return status.state;
      drive.Step(status.command, 0.1);
    }
    return NavigationState::kActive;
  };
  ASSERT_EQ(drive_until_verdict(0.0), NavigationState::kReached);
  const Point2 first_stop = drive.pose().Translation();
  // The viewpoint moved on: the robot drives again, to within the same 1 m of it.
  navigator.MoveGoal({3.5, 2.5}, {});
  EXPECT_EQ(navigator.state(), NavigationState::kActive);
  ASSERT_EQ(drive_until_verdict(0.0), NavigationState::kReached);
  EXPECT_LE((drive.pose().Translation() - Point2(3.5, 2.5)).norm(), 1.0);
  EXPECT_GT((drive.pose().Translation() - first_stop).norm(), 0.5);
}

// Sets out from (1, 1) for the other room's (7, 3) on the plan itself as map, and keeps the
// robot where it is (its wheels stuck, or its body against clutter the map does not show)
// until a verdict or limit_s.
Outcome FailWithoutMoving(const NavigatorOptions& options, double limit_s) {
  const PlanningGrid map = RasterizeFloorPlan(testing::TwoRoomPlan(), 0.05);
  Navigator navigator(options, DriveOptions{});
  navigator.SetGoal({7.0, 3.0}, {}, {1.0, 1.0}, 0.0);
  navigator.UpdateMap(map, {1.0, 1.0, 0.0}, 0.0);
  Outcome outcome;
  outcome.pose = {1.0, 1.0, 0.0};
  for (; outcome.time_s < limit_s && outcome.status.state != NavigationState::kFailed;
       outcome.time_s += 0.1) {
    outcome.status = navigator.Update(outcome.pose, outcome.time_s);
  }
  return outcome;
}

TEST(NavigatorTest, GivesUpOnceThePathShouldHaveBeenDrivenAndTheTimeoutMore) {
  NavigatorOptions options;
  options.timeout_s = 5.0;
  options.stuck_timeout_s = 1000.0;  // only the give-up time may fire
  const auto [status, t, pose] = FailWithoutMoving(options, 100.0);
  ASSERT_EQ(status.state, NavigationState::kFailed);
  EXPECT_NE(status.reason.find("5 s more than its path takes"), std::string::npos) << status.reason;
  EXPECT_FALSE(status.stuck);
  // The goal is 6.3 m away as the crow flies, 12.6 s at 0.5 m/s; the path through the door
  // is longer, but not twice as long.
  EXPECT_GT(t, 5.0 + 12.6);
  EXPECT_LT(t, 5.0 + 2.0 * 12.6);
}

TEST(NavigatorTest, ARobotThatStopsMovingFailsAsStuck) {
  const auto [status, t, pose] = FailWithoutMoving(NavigatorOptions{}, 30.0);
  ASSERT_EQ(status.state, NavigationState::kFailed);
  EXPECT_TRUE(status.stuck) << status.reason;
  EXPECT_NE(status.reason.find("stuck"), std::string::npos) << status.reason;
  EXPECT_LT(t, 11.0);
}

}  // namespace
}  // namespace sceam
