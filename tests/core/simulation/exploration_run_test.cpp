#include "sceam/simulation/exploration_run.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <optional>

#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/simulation/in_process_exploration_service.hpp"
#include "sceam/simulation/run_metrics.hpp"
#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

// A coarse simulation keeps each run to a fraction of a second: 360 beams at 4 Hz.
ExplorationRunOptions FastOptions(std::uint64_t seed) {
  ExplorationRunOptions options;
  options.lidar.beams = 360;
  options.lidar.rate_hz = 4.0;
  options.max_sim_time_s = 600.0;
  options.Seed(seed);
  return options;
}

struct RunResult {
  RunRecord record;
  RunMetrics metrics;
};

RunResult Explore(const MultiPolygon& plan, StrategyPreset preset, std::uint64_t seed,
                  const std::function<void(ExplorationRunOptions&)>& configure = nullptr) {
  const World world(plan, RoomMap::FromBoxes(testing::TwoRoomBoxes()));
  InProcessExplorationService service(MapperOptions{}, preset, StrategyOptions{});
  ExplorationRunOptions options = FastOptions(seed);
  if (configure) configure(options);
  ExplorationRun run(world, service, options);
  RunResult result;
  result.record = run.Run();
  const Result<PlanningGrid> map = service.Occupancy();
  result.metrics = ComputeRunMetrics(world, result.record, *map, {{2.0, 2.0}, {6.2, 2.0}});
  return result;
}

class ExplorationRunTest : public ::testing::TestWithParam<StrategyPreset> {};

TEST_P(ExplorationRunTest, ExploresTwoRoomsToCompletion) {
  const RunResult result = Explore(testing::TwoRoomPlan(), GetParam(), 1);
  EXPECT_EQ(result.record.stop, StopReason::kExplored) << result.record.stop_message;
  EXPECT_GE(result.metrics.area_explored, 0.9);
  EXPECT_LT(result.metrics.false_free_percent, 2.0);
  EXPECT_GT(result.metrics.goals_reached, 0);
  EXPECT_LT(result.metrics.trajectory_rms_error_m, 0.2);
  EXPECT_EQ(result.metrics.rooms_visited, 2);
  EXPECT_TRUE(result.metrics.rooms_missed.empty());
}

INSTANTIATE_TEST_SUITE_P(Strategies, ExplorationRunTest,
                         ::testing::Values(StrategyPreset::kSceam, StrategyPreset::kIsceam,
                                           StrategyPreset::kNearestFrontier,
                                           StrategyPreset::kInformationGreedy,
                                           StrategyPreset::kHybrid25, StrategyPreset::kHybrid50,
                                           StrategyPreset::kHybrid75),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(ExplorationRunSeedTest, SameSeedSameMetrics) {
  const RunResult a = Explore(testing::TwoRoomPlan(), StrategyPreset::kSceam, 5);
  const RunResult b = Explore(testing::TwoRoomPlan(), StrategyPreset::kSceam, 5);
  EXPECT_EQ(a.metrics.area_explored, b.metrics.area_explored);
  EXPECT_EQ(a.metrics.false_free_percent, b.metrics.false_free_percent);
  EXPECT_EQ(a.metrics.path_length_m, b.metrics.path_length_m);
  EXPECT_EQ(a.metrics.sim_time_s, b.metrics.sim_time_s);
  EXPECT_EQ(a.metrics.decisions, b.metrics.decisions);
  EXPECT_EQ(a.metrics.goals_reached, b.metrics.goals_reached);
  EXPECT_EQ(a.metrics.goals_failed, b.metrics.goals_failed);
  EXPECT_EQ(a.metrics.rooms_visited, b.metrics.rooms_visited);
  EXPECT_EQ(a.metrics.viewpoint_error_mean_m, b.metrics.viewpoint_error_mean_m);
  EXPECT_EQ(a.metrics.path_repetition, b.metrics.path_repetition);
  EXPECT_EQ(a.metrics.oracle_ratio, b.metrics.oracle_ratio);
  EXPECT_EQ(a.metrics.trajectory_rms_error_m, b.metrics.trajectory_rms_error_m);
  EXPECT_EQ(a.metrics.stop_reason, b.metrics.stop_reason);
  ASSERT_EQ(a.record.samples.size(), b.record.samples.size());
  EXPECT_EQ(a.record.samples.back().estimate.x, b.record.samples.back().estimate.x);
}

TEST(ExplorationRunSeedTest, GoalsFollowTheViewpointAsItsRoomComesIntoView) {
  // Room B's first viewpoint is that of the wedge seen through the door; planning while
  // driving moves the goal as the room opens up, so the robot stands nearer its middle.
  for (std::uint64_t seed : {1, 2, 3}) {
    auto plan_every = [](double period_s) {
      return [period_s](ExplorationRunOptions& options) {
        options.retarget_period_s = period_s;
        options.max_arrival_checks = 0;
      };
    };
    const RunResult once =
        Explore(testing::TwoRoomPlan(), StrategyPreset::kSceam, seed, plan_every(0.0));
    const RunResult following =
        Explore(testing::TwoRoomPlan(), StrategyPreset::kSceam, seed, plan_every(1.0));
    ASSERT_TRUE(once.metrics.viewpoint_error_mean_m && following.metrics.viewpoint_error_mean_m);
    std::printf("seed %d: viewpoint error %.2f m planning on arrival, %.2f m every second\n",
                static_cast<int>(seed), *once.metrics.viewpoint_error_mean_m,
                *following.metrics.viewpoint_error_mean_m);
    EXPECT_GT(following.metrics.decisions, once.metrics.decisions);
    EXPECT_EQ(following.record.stop, StopReason::kExplored);
    EXPECT_EQ(following.metrics.rooms_visited, 2);
    EXPECT_LT(*following.metrics.viewpoint_error_mean_m, *once.metrics.viewpoint_error_mean_m);
  }
}

TEST(ExplorationRunSeedTest, ADoorNarrowerThanTheRobotEndsWithAFailedGoalAndAReason) {
  // The body is 0.4 m wide; the door 0.3 m. Room B is seen through the door, never entered.
  const RunResult result = Explore(testing::TwoRoomPlan(0.3), StrategyPreset::kNearestFrontier, 1);
  EXPECT_EQ(result.record.stop, StopReason::kNoReachableGoal) << result.record.stop_message;
  EXPECT_LT(result.record.sim_time_s, 300.0);
  const auto failed =
      std::find_if(result.record.goals.begin(), result.record.goals.end(),
                   [](const GoalRecord& goal) { return goal.outcome != GoalOutcome::kReached; });
  ASSERT_NE(failed, result.record.goals.end());
  EXPECT_FALSE(failed->reason.empty());
  EXPECT_GT(failed->position.x(), 4.0);  // the goal lay beyond the door
  EXPECT_FALSE(result.record.stop_message.empty());
  // Part of room B was never in sight of a place the robot fits: the ceiling says so, and
  // what the robot mapped is the larger share of it.
  EXPECT_LT(result.metrics.explorable_fraction, 0.95);
  EXPECT_GT(result.metrics.explorable_fraction, 0.5);
  EXPECT_GT(result.metrics.area_explored_of_explorable, result.metrics.area_explored);
  // Room B is the one missed, and the metrics say where it is.
  ASSERT_EQ(result.metrics.rooms_missed.size(), 1u);
  const MissedRoom& missed = result.metrics.rooms_missed[0];
  EXPECT_EQ(missed.room, 1);
  EXPECT_DOUBLE_EQ(missed.bounds.min.x(), 4.1);
  EXPECT_DOUBLE_EQ(missed.bounds.max.x(), 8.3);
  EXPECT_NEAR(missed.area_m2, 4.2 * 4.2, 1e-9);
}

}  // namespace
}  // namespace sceam
