#include "experiment.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "bench_runner.hpp"
#include "experiment_inputs.hpp"
#include "metrics_json.hpp"

namespace sceam::sim {
namespace {

// Two 4 m rooms joined by a 1 m door; rooms as ground truth.
ExperimentPlan TwoRooms() {
  MultiPolygon plan{{{{0, 0},
                      {4, 0},
                      {4, 1.5},
                      {4.2, 1.5},
                      {4.2, 0},
                      {8.2, 0},
                      {8.2, 4},
                      {4.2, 4},
                      {4.2, 2.5},
                      {4, 2.5},
                      {4, 4},
                      {0, 4}},
                     {}}};
  return PrepareExperimentPlan("two_rooms", std::move(plan),
                               RoomMap::FromBoxes({{{0, 0}, {4.1, 4}}, {{4.1, 0}, {8.2, 4}}}),
                               "test");
}

ExperimentPlan TenRoomHouse(std::uint64_t seed) {
  HouseOptions house;
  house.rooms = 10;
  house.seed = seed;
  return GeneratedExperimentPlan(house);
}

ExperimentSettings Coarse(StrategyPreset strategy, std::uint64_t seed) {
  ExperimentSettings settings;
  settings.strategy = strategy;
  settings.seed = seed;
  settings.run.lidar.beams = 360;
  settings.run.lidar.rate_hz = 4.0;
  settings.run.max_sim_time_s = 600.0;
  return settings;
}

nlohmann::json WithoutWallClock(nlohmann::json metrics) {
  metrics.erase("wall_clock");
  return metrics;
}

class ExperimentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { plan_ = new ExperimentPlan(TwoRooms()); }
  static void TearDownTestSuite() { delete plan_; }
  static ExperimentPlan* plan_;
};

ExperimentPlan* ExperimentTest::plan_ = nullptr;

TEST_F(ExperimentTest, SameSeedSameMetricsJsonButTheWallClock) {
  const ExperimentResult first = RunExperiment(*plan_, Coarse(StrategyPreset::kSceam, 3));
  const ExperimentResult second = RunExperiment(*plan_, Coarse(StrategyPreset::kSceam, 3));
  const nlohmann::json a = ExperimentToJson(*plan_, first);
  const nlohmann::json b = ExperimentToJson(*plan_, second);
  EXPECT_EQ(WithoutWallClock(a).dump(), WithoutWallClock(b).dump());
  EXPECT_TRUE(a.contains("wall_clock"));
  EXPECT_TRUE(a["metrics"]["completed"].get<bool>()) << a["metrics"].dump();
  EXPECT_EQ(a["metrics"]["rooms_visited"].get<int>(), 2);
  const ExperimentResult other = RunExperiment(*plan_, Coarse(StrategyPreset::kSceam, 4));
  EXPECT_NE(WithoutWallClock(ExperimentToJson(*plan_, other)).dump(), WithoutWallClock(a).dump());
}

// Room A 4 m x 4 m, room B 2 m x 4 m, and between them a door narrower than the robot:
// each room is explorable from inside and the other only through the door.
TEST(ExperimentExplorableTest, EachStartOnAPlanGetsItsOwnCeiling) {
  MultiPolygon narrow_door{{{{0, 0},
                             {4, 0},
                             {4, 1.85},
                             {4.2, 1.85},
                             {4.2, 0},
                             {6.2, 0},
                             {6.2, 4},
                             {4.2, 4},
                             {4.2, 2.15},
                             {4, 2.15},
                             {4, 4},
                             {0, 4}},
                            {}}};
  const ExperimentPlan plan =
      PrepareExperimentPlan("narrow_door", std::move(narrow_door), {}, "none");
  ExperimentSettings settings = Coarse(StrategyPreset::kNearestFrontier, 1);
  settings.run.max_sim_time_s = 60.0;
  settings.run.start = Pose2{2.0, 2.0, 0.0};
  const ExperimentResult from_a = RunExperiment(plan, settings);
  settings.run.start = Pose2{5.2, 2.0, 0.0};
  const ExperimentResult from_b = RunExperiment(plan, settings);
  settings.run.start = Pose2{2.0, 2.0, 0.0};
  settings.seed = 2;
  const ExperimentResult from_a_again = RunExperiment(plan, settings);
  // Either room sees most of the other through the door, not all of it, and not the same.
  for (const ExperimentResult* result : {&from_a, &from_b}) {
    EXPECT_GT(result->metrics.explorable_fraction, 0.8);
    EXPECT_LT(result->metrics.explorable_fraction, 0.95);
  }
  EXPECT_NE(from_b.metrics.explorable_fraction, from_a.metrics.explorable_fraction);
  EXPECT_EQ(from_a_again.metrics.explorable_fraction, from_a.metrics.explorable_fraction);
  EXPECT_GE(from_a.metrics.area_explored_of_explorable, from_a.metrics.area_explored);
}

// A real office map (ROS map_server): nearest frontier drives into a narrow passage at
// its west end that the map then closes behind it (every frontier left unreachable, at
// 75 % of the area, when it neither backs out nor squeezes through). Seed 1, planning
// every 2 s while driving.
TEST(ExperimentBacktrackTest, ARobotCorneredOnItsOwnMapBacksOutTheWayItCame) {
  const Result<ExperimentPlan> plan = LoadExperimentPlan(
      std::string(SCEAM_SHARED_DIR) + "/data/maps/UMA_236_237/UMA_236_237.yaml", std::nullopt);
  ASSERT_TRUE(plan) << plan.error().ToString();
  ExperimentSettings settings;
  settings.strategy = StrategyPreset::kNearestFrontier;
  settings.run.retarget_period_s = 2.0;
  const ExperimentResult backed_out = RunExperiment(*plan, settings);
  settings.run.max_backtracks = 0;
  const ExperimentResult cornered = RunExperiment(*plan, settings);
  EXPECT_EQ(cornered.record.stop, StopReason::kNoReachableGoal);
  EXPECT_LT(cornered.metrics.area_explored, 0.85);
  EXPECT_GE(backed_out.record.backtracks, 1);
  EXPECT_GT(backed_out.metrics.area_explored, 0.9);
  EXPECT_LT(backed_out.record.bumps, 50);
  // The passage is closed only by the robot's safety margin: squeezing gets it out too.
  settings.strategy_options.goals.paths.squeeze_radius_m = 0.2;
  const ExperimentResult squeezed_out = RunExperiment(*plan, settings);
  EXPECT_EQ(squeezed_out.record.backtracks, 0);
  EXPECT_GT(squeezed_out.metrics.area_explored, 0.9);
}

// Generated house 13: the corridor's last door is seen only edge-on, and the middle of
// the frontier behind it, a streak of free cells through the doorway, has no room for the
// robot. SCEAM's completion goes to the frontier's reachable end instead (it stopped at
// 87.7 % of the area without that fallback).
TEST(ExperimentFallbackTest, ARoomGlimpsedEdgeOnThroughItsDoorIsStillExplored) {
  const ExperimentPlan plan = TenRoomHouse(13);
  ExperimentSettings settings;
  settings.strategy = StrategyPreset::kSceam;
  const ExperimentResult result = RunExperiment(plan, settings);
  EXPECT_EQ(result.record.stop, StopReason::kExplored);
  EXPECT_GT(result.metrics.area_explored, 0.98);
  // Rooms count only where the robot stood at a goal: since a frontier seen from afar gives
  // way, a room whose viewpoint the memory forgot on the way through can go without one
  // (the clang build of this run stands in 10 of the 11, the gcc build in all 11).
  EXPECT_GE(result.metrics.rooms_visited, result.metrics.rooms - 1);
}

// Generated house 8: SCEAM reached viewpoints of rooms half seen through their doors (up to
// 3.4 m from the complete-map viewpoint) and the memory then forgot the rooms' better
// viewpoints. Asked again on arrival, the robot drives on to them.
TEST(ExperimentArrivalCheckTest, AViewpointThatMovedAsTheRobotArrivedIsDrivenOnTo) {
  const ExperimentPlan plan = TenRoomHouse(8);
  ExperimentSettings settings = Coarse(StrategyPreset::kSceam, 1);
  settings.run.max_arrival_checks = 0;
  const ExperimentResult unchecked = RunExperiment(plan, settings);
  settings.run.max_arrival_checks = 3;
  const ExperimentResult checked = RunExperiment(plan, settings);
  ASSERT_TRUE(unchecked.metrics.viewpoint_goal_error_mean_m &&
              checked.metrics.viewpoint_goal_error_mean_m);
  std::printf("viewpoint goals %.2f m from the plan's unchecked, %.2f m checked on arrival\n",
              *unchecked.metrics.viewpoint_goal_error_mean_m,
              *checked.metrics.viewpoint_goal_error_mean_m);
  EXPECT_LT(*checked.metrics.viewpoint_goal_error_mean_m,
            *unchecked.metrics.viewpoint_goal_error_mean_m);
  EXPECT_EQ(checked.record.stop, StopReason::kExplored);
  EXPECT_GE(checked.metrics.rooms_visited, unchecked.metrics.rooms_visited);
  // The goal on record is where the robot stood, not one it was sent on from.
  for (const GoalRecord& goal : checked.record.goals) {
    if (goal.kind != GoalKind::kViewpoint || goal.outcome != GoalOutcome::kReached) continue;
    EXPECT_LE((goal.true_pose.Translation() - goal.position).norm(), 1.2);
  }
}

TEST(ExperimentFrontierReleaseTest, AFrontierSeenFromAfarGivesWayToTheNextGoal) {
  const ExperimentPlan plan = TenRoomHouse(4);
  ExperimentSettings settings = Coarse(StrategyPreset::kNearestFrontier, 1);
  const ExperimentResult released = RunExperiment(plan, settings);
  int releases = 0;
  for (const GoalRecord& goal : released.record.goals) {
    if (goal.reason != kFrontierSeenOnTheWay) continue;
    ++releases;
    EXPECT_EQ(goal.outcome, GoalOutcome::kSuperseded);
    // Released only while still 1.5 m away (the estimate drives; the record is true).
    EXPECT_GE((goal.true_pose.Translation() - goal.position).norm(), 1.4);
  }
  EXPECT_GT(releases, 0);
  settings.run.seen_frontier_release_m = std::numeric_limits<double>::infinity();
  const ExperimentResult kept = RunExperiment(plan, settings);
  for (const GoalRecord& goal : kept.record.goals) {
    EXPECT_NE(goal.reason, kFrontierSeenOnTheWay);
  }
}

TEST_F(ExperimentTest, BenchResultsDoNotDependOnTheNumberOfJobs) {
  BenchSpec spec;
  spec.strategies = {StrategyPreset::kNearestFrontier, StrategyPreset::kSceam};
  spec.runs = 2;
  spec.settings = Coarse(StrategyPreset::kSceam, 0);
  const std::vector<ExperimentPlan> plans{*plan_};
  spec.jobs = 1;
  const std::vector<ExperimentResult> serial = RunBench(plans, spec);
  spec.jobs = 2;
  int done = 0;
  const std::vector<ExperimentResult> parallel =
      RunBench(plans, spec, [&](const ExperimentResult&) { ++done; });
  ASSERT_EQ(serial.size(), 4u);
  ASSERT_EQ(parallel.size(), 4u);
  EXPECT_EQ(done, 4);
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].strategy, parallel[i].strategy);
    EXPECT_EQ(serial[i].seed, parallel[i].seed);
    EXPECT_EQ(MetricsToJson(serial[i].metrics).dump(), MetricsToJson(parallel[i].metrics).dump());
  }
  EXPECT_EQ(serial[0].seed, 1u);
  EXPECT_EQ(serial[1].seed, 2u);
}

}  // namespace
}  // namespace sceam::sim
