#include "sceam/exploration/frontier_strategy.hpp"

#include <gtest/gtest.h>

#include "decision_fixtures.hpp"

namespace sceam {
namespace {

class FrontierStrategyTest : public ::testing::Test {
 protected:
  // A 10 m x 4 m hall known up to x = 7 m (a 4 m frontier there) with an unseen 0.6 m
  // crate near the robot's corner (a 2.4 m frontier around it, 1 m from the robot).
  FrontierStrategyTest()
      : plan_(testing::Box(0, 0, 10, 4)), grid_(RasterizeFloorPlan(plan_, 0.05)) {
    FillOutside(grid_, testing::Box(-1, -1, 7, 5), kUnknownCell);
    for (int y = grid_.CellAt({0, 3.0}).y; y < grid_.CellAt({0, 3.6}).y; ++y) {
      for (int x = grid_.CellAt({1.0, 0}).x; x < grid_.CellAt({1.6, 0}).x; ++x) {
        grid_.values[grid_.Index({x, y})] = kUnknownCell;
      }
    }
  }

  Plan Decide(const FrontierStrategyOptions& options, const Pose2& robot = Pose2{2, 2, 0}) {
    return FrontierStrategy(options, GoalPlanningOptions{})
        .Decide(MapView{plan_, grid_, {}}, robot, state_);
  }

  static bool NearCrate(const Point2& p) { return p.x() < 2.0 && p.y() > 2.5; }

  // The hall's end is the one goal left; the crate's frontier was dropped.
  static void ExpectTheCrateDropped(const Plan& plan) {
    ASSERT_EQ(plan.goals.size(), 1u);
    EXPECT_GT(plan.goals[0].position.x(), 6.0);
    ASSERT_EQ(plan.dropped.size(), 1u);
    EXPECT_EQ(plan.dropped[0].reason, GoalDropReason::kBlacklisted);
    EXPECT_TRUE(NearCrate(plan.dropped[0].position));
  }

  MultiPolygon plan_;
  PlanningGrid grid_;
  StrategyState state_;
};

TEST_F(FrontierStrategyTest, NearestFrontierGoesToTheCrateFirst) {
  const Plan plan = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(plan.goals.size(), 2u);
  EXPECT_TRUE(NearCrate(plan.goals[0].position)) << plan.goals[0].position.transpose();
  EXPECT_GT(plan.goals[1].position.x(), 6.0);
  EXPECT_FALSE(plan.done);
  EXPECT_FALSE(plan.path.empty());
  // score = -(1 · path length - 0 · size)
  EXPECT_NEAR(plan.goals[0].score, -plan.goals[0].distance_m, 1e-12);
  EXPECT_FALSE(plan.visibility_mesh.has_value());
}

TEST_F(FrontierStrategyTest, AFrontierThatStayedWhereTheRobotStoodIsNotAGoalAgain) {
  const Plan first = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(first.goals.size(), 2u);
  ASSERT_TRUE(state_.Report(first.goals[0].id, std::nullopt, true));  // the crate's
  const Plan second = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_NO_FATAL_FAILURE(ExpectTheCrateDropped(second));
  ASSERT_TRUE(state_.Report(second.goals[0].id, std::nullopt, true));
  const Plan third = Decide(FrontierStrategyOptions::NearestFrontier());
  EXPECT_TRUE(third.done);
  EXPECT_EQ(third.status, PlanStatus::kExplored);
  EXPECT_EQ(third.reason,
            "no frontier reachable from the robot is left (2 more where the robot stood already)");
}

// Sets every open cell within one cell of the crate to `value`.
void SetCrateFace(PlanningGrid& grid, std::int8_t value) {
  for (int y = grid.CellAt({0, 2.95}).y; y <= grid.CellAt({0, 3.6}).y; ++y) {
    for (int x = grid.CellAt({0.95, 0}).x; x <= grid.CellAt({1.6, 0}).x; ++x) {
      if (!CellThresholds::IsUnknown(grid.At({x, y}))) grid.values[grid.Index({x, y})] = value;
    }
  }
}

// A wall's face that grazing beams wear open beside the unknown inside the wall, and a
// head-on beam shuts: the crate's face, here.
TEST_F(FrontierStrategyTest, AFrontierThatClosedBesideTheUnknownAndOpenedAgainIsNotAGoal) {
  const Plan first = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(first.goals.size(), 2u);
  ASSERT_TRUE(NearCrate(first.goals[0].position));
  SetCrateFace(grid_, kOccupiedCell);
  const Plan closed = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(closed.goals.size(), 1u);
  ASSERT_EQ(state_.closed_frontiers.size(), 1u);
  EXPECT_TRUE(NearCrate(state_.closed_frontiers[0]));
  SetCrateFace(grid_, kFreeCell);
  ASSERT_NO_FATAL_FAILURE(
      ExpectTheCrateDropped(Decide(FrontierStrategyOptions::NearestFrontier())));
  // Off, the frontier is a goal again.
  FrontierStrategyOptions off = FrontierStrategyOptions::NearestFrontier();
  off.reopened_radius_m = 0.0;
  EXPECT_TRUE(NearCrate(Decide(off).goals[0].position));
}

// Gone with no unknown beside the goals' cells, then open again where they were (the first
// map back, as a worn face opens again): the robot has looked there already.
TEST_F(FrontierStrategyTest, AFrontierSeenThroughThatOpenedAgainIsNotAGoal) {
  ASSERT_EQ(Decide(FrontierStrategyOptions::NearestFrontier()).goals.size(), 2u);
  const std::vector<std::int8_t> unseen = grid_.values;
  grid_ = RasterizeFloorPlan(plan_, 0.05);  // the crate's corner and the hall's end seen
  const Plan seen = Decide(FrontierStrategyOptions::NearestFrontier());
  EXPECT_TRUE(seen.done);
  EXPECT_EQ(state_.closed_frontiers.size(), 2u);
  EXPECT_TRUE(state_.frontier_goals.empty());
  grid_.values = unseen;
  const Plan again = Decide(FrontierStrategyOptions::NearestFrontier());
  EXPECT_TRUE(again.done);
  EXPECT_EQ(again.reason,
            "no frontier reachable from the robot is left (2 more that closed and opened again)");
}

// A wall across the hall cuts its end off: that frontier was neither seen nor closed.
TEST_F(FrontierStrategyTest, AFrontierCutOffFromTheRobotIsAGoalAgainOnceTheWayOpens) {
  ASSERT_EQ(Decide(FrontierStrategyOptions::NearestFrontier()).goals.size(), 2u);
  const std::vector<std::int8_t> open = grid_.values;
  for (int y = 0; y < grid_.height; ++y) {
    for (int x = grid_.CellAt({4.0, 0}).x; x <= grid_.CellAt({4.1, 0}).x; ++x) {
      grid_.values[grid_.Index({x, y})] = kOccupiedCell;
    }
  }
  const Plan cut = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(cut.goals.size(), 1u);
  EXPECT_TRUE(NearCrate(cut.goals[0].position));
  EXPECT_TRUE(state_.closed_frontiers.empty());
  grid_.values = open;
  const Plan reopened = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(reopened.goals.size(), 2u);
  EXPECT_GT(reopened.goals[1].position.x(), 6.0);
}

TEST_F(FrontierStrategyTest, InformationGreedyGoesToTheWidestFrontier) {
  const Plan plan = Decide(FrontierStrategyOptions::InformationGreedy());
  ASSERT_EQ(plan.goals.size(), 2u);
  EXPECT_GT(plan.goals[0].position.x(), 6.0);
  EXPECT_GT(plan.goals[0].score, plan.goals[1].score);
}

TEST_F(FrontierStrategyTest, MiddleCellLiesHalfWayAlongTheFrontier) {
  FrontierStrategyOptions options = FrontierStrategyOptions::InformationGreedy();
  options.goal_cell = FrontierGoalCell::kMiddle;
  const Plan plan = Decide(options);
  ASSERT_FALSE(plan.goals.empty());
  EXPECT_NEAR(plan.goals[0].requested.y(), 2.0, 0.15);
}

TEST_F(FrontierStrategyTest, FailedFrontierIsSkipped) {
  const Plan first = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_TRUE(state_.ReportFailed(first.goals[0].id));
  const Plan second = Decide(FrontierStrategyOptions::NearestFrontier());
  ASSERT_EQ(second.goals.size(), 1u);
  EXPECT_GT(second.goals[0].position.x(), 6.0);
  EXPECT_EQ(second.goals[0].id, first.goals[1].id);
}

TEST_F(FrontierStrategyTest, DoneWhenTheMapIsComplete) {
  grid_ = RasterizeFloorPlan(plan_, 0.05);
  const Plan plan = Decide(FrontierStrategyOptions::NearestFrontier());
  EXPECT_TRUE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kExplored);
  EXPECT_TRUE(plan.candidates.empty());
}

}  // namespace
}  // namespace sceam
