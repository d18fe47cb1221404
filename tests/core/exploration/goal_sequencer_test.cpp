#include "sceam/exploration/goal_sequencer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "decision_fixtures.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam {
namespace {

class GoalSequencerTest : public ::testing::Test {
 protected:
  // A 10 m x 6 m hall with a closed 2 m x 2 m store room in its corner (x, y in [8, 10] x
  // [4, 6], walls 0.2 m).
  GoalSequencerTest() : grid_(RasterizeFloorPlan(testing::Box(0, 0, 10, 6), 0.05)) {
    for (int y = 0; y < grid_.height; ++y) {
      for (int x = 0; x < grid_.width; ++x) {
        const Point2 c = grid_.CellCenter({x, y});
        const bool wall = c.x() > 7.8 && c.y() > 3.8 && (c.x() < 8.0 || c.y() < 4.0);
        if (wall) grid_.values[grid_.Index({x, y})] = kOccupiedCell;
      }
    }
  }

  Plan Sequence(const std::vector<GoalCandidate>& candidates, const Pose2& robot = Pose2{1, 1, 0},
                const GoalOrdering& ordering = {}) {
    Plan plan;
    SequenceGoals(candidates, ordering, grid_, robot, options_, state_, plan);
    return plan;
  }

  PlanningGrid grid_;
  GoalPlanningOptions options_;
  StrategyState state_;
};

TEST_F(GoalSequencerTest, GoalsInAWallsInflationMoveToTheNearestFreeCell) {
  const Plan plan = Sequence({{{5.0, 5.95}, 1.0, 0.0}});  // 5 cm from the top wall
  ASSERT_EQ(plan.goals.size(), 1u);
  EXPECT_EQ(plan.goals[0].requested, Point2(5.0, 5.95));
  EXPECT_LE(plan.goals[0].position.y(), 6.0 - 0.25 + 1e-9);  // clear of the wall by the radius
  EXPECT_LT((plan.goals[0].position - plan.goals[0].requested).norm(), 0.5);
}

TEST_F(GoalSequencerTest, EveryDroppedGoalSaysWhy) {
  options_.region = testing::Box(-1, -1, 9.5, 7);
  options_.paths.goal_snap_radius_m = 0.3;
  state_.ReportFailed(Point2(3, 3));
  const Plan plan = Sequence({
      {{9.8, 1.0}, 1.0, 0.0},    // outside the region
      {{3.2, 3.0}, 1.0, 0.0},    // near the failed goal
      {{5.0, 6.3}, 1.0, 0.0},    // deep in the outer wall
      {{9.0, 5.0}, 1.0, 0.0},    // in the closed store room
      {{6.04, 2.04}, 1.0, 0.0},  // a good goal
      {{6.06, 2.06}, 0.5, 0.0},  // the same cell, lower score
  });
  ASSERT_EQ(plan.goals.size(), 1u);
  EXPECT_EQ(plan.goals[0].requested, Point2(6.04, 2.04));
  std::vector<GoalDropReason> reasons;
  for (const DroppedGoal& dropped : plan.dropped) reasons.push_back(dropped.reason);
  EXPECT_EQ(reasons, (std::vector<GoalDropReason>{
                         GoalDropReason::kOutsideRegion, GoalDropReason::kBlacklisted,
                         GoalDropReason::kNoTraversableCell, GoalDropReason::kDuplicate,
                         GoalDropReason::kUnreachable}));
}

TEST_F(GoalSequencerTest, AGoalThatCannotBeReachedGoesToItsFallback) {
  GoalCandidate in_store_room{{9.0, 5.0}, 1.0, 0.0};
  in_store_room.fallback = Point2(7.0, 5.0);  // outside the store room's wall
  GoalCandidate in_the_wall{{5.0, 6.3}, 1.0, 0.0};
  in_the_wall.fallback = Point2(5.0, 5.0);
  GoalCandidate nowhere{{9.0, 4.5}, 1.0, 0.0};
  nowhere.fallback = Point2(9.5, 5.5);  // in the store room too
  options_.paths.goal_snap_radius_m = 0.3;
  const Plan plan = Sequence({in_store_room, in_the_wall, nowhere});
  ASSERT_EQ(plan.goals.size(), 2u);
  std::vector<Point2> positions;
  for (const PlannedGoal& goal : plan.goals) {
    positions.push_back(goal.position);
    EXPECT_TRUE(std::isfinite(goal.distance_m));
  }
  std::sort(positions.begin(), positions.end(),
            [](const Point2& a, const Point2& b) { return a.x() < b.x(); });
  EXPECT_LT((positions[0] - Point2(5.0, 5.0)).norm(), 0.1);  // a cell centre
  EXPECT_LT((positions[1] - Point2(7.0, 5.0)).norm(), 0.1);
  ASSERT_EQ(plan.dropped.size(), 1u);
  EXPECT_EQ(plan.dropped[0].position, Point2(9.0, 4.5));
  EXPECT_EQ(plan.dropped[0].reason, GoalDropReason::kUnreachable);
  // Without their fallbacks the first two are dropped.
  in_store_room.fallback.reset();
  in_the_wall.fallback.reset();
  EXPECT_TRUE(Sequence({in_store_room, in_the_wall}).goals.empty());
}

TEST_F(GoalSequencerTest, AFallbackTheRobotFailedToReachIsNotUsedAgain) {
  GoalCandidate in_store_room{{9.0, 5.0}, 1.0, 0.0};
  in_store_room.fallback = Point2(7.0, 5.0);
  options_.paths.goal_snap_radius_m = 0.3;
  ASSERT_EQ(Sequence({in_store_room}).goals.size(), 1u);
  state_.ReportFailed(Point2(7.05, 5.0));  // the fallback's cell centre, as planned
  const Plan plan = Sequence({in_store_room});
  EXPECT_TRUE(plan.goals.empty());
  ASSERT_EQ(plan.dropped.size(), 1u);
  EXPECT_EQ(plan.dropped[0].reason, GoalDropReason::kUnreachable);
}

TEST_F(GoalSequencerTest, AGoalBehindAGapNarrowerThanTheRobotsMarginIsReachedBySqueezing) {
  // The store room's wall gets a 0.45 m gap: shut at the robot's 0.25 m radius, open at
  // the 0.2 m squeeze.
  for (int y = 0; y < grid_.height; ++y) {
    for (int x = 0; x < grid_.width; ++x) {
      const Point2 c = grid_.CellCenter({x, y});
      if (c.x() > 7.8 && c.x() < 8.0 && c.y() > 4.8 && c.y() < 5.25) {
        grid_.values[grid_.Index({x, y})] = kFreeCell;
      }
    }
  }
  const GoalCandidate in_store_room{{9.0, 5.0}, 1.0, 0.0};
  options_.paths.squeeze_radius_m = 0.2;
  const Plan squeezed = Sequence({in_store_room});
  ASSERT_EQ(squeezed.status, PlanStatus::kGoalsAhead) << squeezed.reason;
  EXPECT_EQ(squeezed.clearance_m, 0.2);
  EXPECT_EQ(squeezed.goals[0].clearance_m, 0.2);
  EXPECT_NE(squeezed.reason.find("with 0.2 m clearance"), std::string::npos) << squeezed.reason;
  EXPECT_TRUE(squeezed.dropped.empty());
  ASSERT_FALSE(squeezed.path.empty());
  EXPECT_LT((squeezed.path.back() - squeezed.goals[0].position).norm(), 1e-9);

  // A goal the robot reaches with its margin comes first, the squeezed one after it (not
  // dropped: a goal missing from a plan would count as seen to).
  const Plan with_margin = Sequence({in_store_room, {{5.0, 3.0}, 0.5, 0.0}});
  ASSERT_EQ(with_margin.goals.size(), 2u);
  EXPECT_EQ(with_margin.goals[0].requested, Point2(5.0, 3.0));
  EXPECT_FALSE(with_margin.goals[0].clearance_m);
  EXPECT_EQ(with_margin.goals[1].requested, in_store_room.position);
  EXPECT_EQ(with_margin.goals[1].clearance_m, 0.2);
  EXPECT_FALSE(with_margin.clearance_m);  // the path goes to the first, with the margin
  EXPECT_TRUE(with_margin.dropped.empty());
  EXPECT_NE(with_margin.reason.find("the last 1 only with 0.2 m clearance"), std::string::npos)
      << with_margin.reason;

  options_.paths.squeeze_radius_m = 0.0;
  const Plan no_squeeze = Sequence({in_store_room});
  EXPECT_EQ(no_squeeze.status, PlanStatus::kNoReachableGoal);
  EXPECT_FALSE(no_squeeze.clearance_m);
  ASSERT_EQ(no_squeeze.dropped.size(), 1u);
  EXPECT_EQ(no_squeeze.dropped[0].reason, GoalDropReason::kUnreachable);
}

TEST_F(GoalSequencerTest, AGoalInTheMarginsInflationIsKeptBySqueezing) {
  // With no snapping, a goal on a planning cell inside the 0.25 m inflation but outside
  // the 0.15 m one has no traversable cell until the robot squeezes.
  options_.paths.goal_snap_radius_m = 0.0;
  PathPlanningOptions squeezed_paths = options_.paths;
  squeezed_paths.robot_radius_m = 0.15;
  const TraversabilityGrid wide(grid_, options_.paths);
  const TraversabilityGrid tight(grid_, squeezed_paths);
  std::optional<Point2> in_margin;
  for (int y = 0; y < wide.height() && !in_margin; ++y) {
    for (int x = 0; x < wide.width() && !in_margin; ++x) {
      if (!wide.IsTraversable(GridCoord{x, y}) && tight.IsTraversable(GridCoord{x, y})) {
        in_margin = wide.CellCenter(GridCoord{x, y});
      }
    }
  }
  ASSERT_TRUE(in_margin);
  const GoalCandidate by_the_wall{*in_margin, 1.0, 0.0};
  const GoalCandidate open_floor{{5.05, 3.05}, 0.5, 0.0};
  const Plan without = Sequence({by_the_wall, open_floor});
  ASSERT_EQ(without.goals.size(), 1u);
  ASSERT_EQ(without.dropped.size(), 1u);
  EXPECT_EQ(without.dropped[0].reason, GoalDropReason::kNoTraversableCell);

  options_.paths.squeeze_radius_m = 0.15;
  const Plan squeezed = Sequence({by_the_wall, open_floor});
  ASSERT_EQ(squeezed.goals.size(), 2u);
  EXPECT_EQ(squeezed.goals[0].requested, open_floor.position);
  EXPECT_EQ(squeezed.goals[1].requested, by_the_wall.position);
  EXPECT_EQ(squeezed.goals[1].clearance_m, 0.15);
  EXPECT_TRUE(squeezed.dropped.empty());
}

TEST_F(GoalSequencerTest, RobotOffTheFreeSpaceIsReportedNotDone) {
  const Plan plan = Sequence({{{5, 3}, 1.0, 0.0}}, Pose2{-5, -5, 0});
  EXPECT_EQ(plan.status, PlanStatus::kRobotBlocked);
  EXPECT_FALSE(plan.done);
  EXPECT_TRUE(plan.goals.empty());
}

TEST_F(GoalSequencerTest, OpenPathFromTheRobotAlongAHall) {
  const Plan plan = Sequence({{{7, 1}, 0, 0}, {{3, 1}, 0, 0}, {{5, 1}, 0, 0}, {{2, 1}, 0, 0}});
  ASSERT_EQ(plan.goals.size(), 4u);
  for (std::size_t i = 0; i + 1 < plan.goals.size(); ++i) {
    EXPECT_LT(plan.goals[i].position.x(), plan.goals[i + 1].position.x());
  }
  EXPECT_TRUE(plan.order_proven_optimal);
  EXPECT_NEAR(plan.order_length_m, 6.0, 0.15);
}

TEST_F(GoalSequencerTest, ManyGoalsUseTheAntColonyDeterministically) {
  std::vector<GoalCandidate> candidates;
  for (int i = 0; i < 16; ++i)
    candidates.push_back({{0.7 + 0.55 * i, 0.7 + 4.0 * ((i * 7) % 5) / 5.0}, 0, 0});
  const Plan first = Sequence(candidates);
  StrategyState other_state;
  Plan second;
  SequenceGoals(candidates, GoalOrdering{}, grid_, Pose2{1, 1, 0}, options_, other_state, second);
  ASSERT_EQ(first.goals.size(), 16u);
  EXPECT_EQ(first.order_method, OrderMethod::kAntColony);
  EXPECT_FALSE(first.order_proven_optimal);
  ASSERT_EQ(second.goals.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(first.goals[i].position, second.goals[i].position);
  EXPECT_EQ(first.order_length_m, second.order_length_m);
}

TEST_F(GoalSequencerTest, LowestCostOrdering) {
  const GoalOrdering ordering{
      .kind = GoalOrdering::Kind::kLowestCost, .distance_weight = 1.0, .gain_weight = 1.0};
  // cost = path length - gain: (2, 1) costs 1 - 0 = 1, (5, 1) costs 4 - 3.5 = 0.5.
  const Plan plan = Sequence({{{2, 1}, 0, 0.0}, {{5, 1}, 0, 3.5}}, Pose2{1, 1, 0}, ordering);
  ASSERT_EQ(plan.goals.size(), 2u);
  EXPECT_GT(plan.goals[0].position.x(), 4.0);
  EXPECT_NEAR(plan.goals[0].score, -(plan.goals[0].distance_m - 3.5), 1e-12);
}

TEST(StrategyStateTest, IdsFollowGoalsThatMoveALittle) {
  StrategyState state;
  std::vector<PlannedGoal> goals(2);
  goals[0].position = {0, 0};
  goals[1].position = {5, 0};
  state.AssignIds(goals, 0.5);
  EXPECT_EQ(goals[0].id, 1u);
  EXPECT_EQ(goals[1].id, 2u);
  std::vector<PlannedGoal> next(3);
  next[0].position = {5.2, 0};  // goal 2, moved
  next[1].position = {9, 9};    // new
  next[2].position = {0.3, 0};  // goal 1, moved
  state.AssignIds(next, 0.5);
  EXPECT_EQ(next[0].id, 2u);
  EXPECT_EQ(next[1].id, 3u);
  EXPECT_EQ(next[2].id, 1u);
  EXPECT_TRUE(state.ReportFailed(3));
  EXPECT_FALSE(state.ReportFailed(42));
  EXPECT_TRUE(state.IsBlacklisted({9.1, 9}, 0.5));
}

}  // namespace
}  // namespace sceam
