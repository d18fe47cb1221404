#include "sceam/exploration/sceam_strategy.hpp"

#include <gtest/gtest.h>

#include "decision_fixtures.hpp"
#include "sceam/exploration/goal_sequencer.hpp"

namespace sceam {
namespace {

class SceamStrategyTest : public ::testing::Test {
 protected:
  SceamStrategyTest() : plan_(testing::TwoRooms()), grid_(RasterizeFloorPlan(plan_, 0.05)) {}

  Plan Decide(const std::vector<Point2>& nodes, const Pose2& robot,
              const GoalPlanningOptions& goals = {}, const CompletionOptions& completion = {}) {
    const SceamStrategy strategy(ViewpointOptions::Defaults(), SceamMemoryOptions{}, goals,
                                 completion);
    return strategy.Decide(MapView{plan_, grid_, nodes}, robot, state_);
  }

  // Room B never seen: only room A is in the polygon map, and room B's cells are unknown.
  void ForgetRoomB() {
    plan_ = testing::Box(0, 0, 8, 8);
    for (int y = 0; y < grid_.height; ++y) {
      for (int x = 0; x < grid_.width; ++x) {
        if (grid_.CellCenter({x, y}).x() > 8.2) grid_.values[grid_.Index({x, y})] = kUnknownCell;
      }
    }
  }

  MultiPolygon plan_;
  PlanningGrid grid_;
  StrategyState state_;
};

TEST_F(SceamStrategyTest, TrajectoryThroughRoomALeavesOnlyRoomB) {
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0});
  ASSERT_EQ(plan.candidates.size(), 2u);
  ASSERT_EQ(plan.remaining.size(), 1u);
  ASSERT_EQ(plan.goals.size(), 1u);
  EXPECT_GT(plan.goals[0].position.x(), 8.2);
  EXPECT_EQ(plan.status, PlanStatus::kGoalsAhead);
  EXPECT_FALSE(plan.done);
  EXPECT_DOUBLE_EQ(plan.search_radius_m, 2.0);
  EXPECT_TRUE(plan.visibility_mesh.has_value());
  EXPECT_NE(plan.goals[0].id, 0u);
  // Standing within half the memory radius visits a viewpoint.
  EXPECT_DOUBLE_EQ(plan.goals[0].arrival_radius_m, SceamMemoryOptions{}.arrival_radius_m);

  // The path runs from the robot through the door to the goal.
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_LT((plan.path.front() - Point2(6, 4)).norm(), 0.1);
  EXPECT_LT((plan.path.back() - plan.goals[0].position).norm(), 1e-9);
  EXPECT_NEAR(plan.path_length_m, plan.goals[0].distance_m, 1e-9);
  for (std::size_t i = 0; i + 1 < plan.path.size(); ++i) {
    for (double s = 0.0; s <= 1.0; s += 0.01) {
      const Point2 p = plan.path[i] + s * (plan.path[i + 1] - plan.path[i]);
      if (p.x() > 7.9 && p.x() < 8.3) {
        EXPECT_TRUE(p.y() > 3.5 && p.y() < 4.5) << p.transpose();
      }
    }
  }
}

TEST_F(SceamStrategyTest, DoneOnceBothRoomsWereVisited) {
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {15, 4}), Pose2{15, 4, 0});
  EXPECT_EQ(plan.candidates.size(), 2u);
  EXPECT_TRUE(plan.remaining.empty());
  EXPECT_TRUE(plan.goals.empty());
  EXPECT_TRUE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kExplored);
  // 2.0 m decays to 1.0 m, below the 1.3 m minimum: the radius is kept at 2.0.
  EXPECT_DOUBLE_EQ(*state_.search_radius_m, 2.0);
}

TEST_F(SceamStrategyTest, AnUnseenRoomBehindVisitedViewpointsIsExploredThroughItsFrontier) {
  ForgetRoomB();
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0});
  EXPECT_EQ(plan.candidates.size(), 1u);
  EXPECT_TRUE(plan.remaining.empty());
  ASSERT_FALSE(plan.goals.empty());
  EXPECT_FALSE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kGoalsAhead);
  // The frontier is the doorway into room B.
  EXPECT_NEAR(plan.goals[0].position.x(), 8.1, 0.3);
  EXPECT_NEAR(plan.goals[0].position.y(), 4.0, 0.4);
  EXPECT_NE(plan.reason.find("every viewpoint visited"), std::string::npos) << plan.reason;
  // A frontier is seen past only from the frontier itself.
  EXPECT_DOUBLE_EQ(plan.goals[0].arrival_radius_m, GoalCandidate{}.arrival_radius_m);
}

TEST_F(SceamStrategyTest, WithoutCompletionTheMethodStopsAtItsLastViewpoint) {
  ForgetRoomB();
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0}, {},
                           CompletionOptions{.frontiers = false});
  EXPECT_TRUE(plan.goals.empty());
  EXPECT_TRUE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kExplored);
}

TEST_F(SceamStrategyTest, ReachedGoalsCountAsVisited) {
  const Plan first = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0});
  ASSERT_EQ(first.goals.size(), 1u);
  ASSERT_TRUE(state_.ReportReached(first.goals[0].id));
  EXPECT_TRUE(Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0}).done);
}

TEST_F(SceamStrategyTest, FailedGoalIsBlacklisted) {
  const Plan first = Decide({}, Pose2{6, 4, 0});
  ASSERT_EQ(first.goals.size(), 2u);
  const std::uint64_t failed = first.goals[0].id;
  ASSERT_TRUE(state_.ReportFailed(failed));
  const Plan second = Decide({}, Pose2{6, 4, 0});
  ASSERT_EQ(second.goals.size(), 1u);
  EXPECT_NE(second.goals[0].id, failed);
  EXPECT_EQ(second.goals[0].id, first.goals[1].id);  // the other goal keeps its id
  ASSERT_EQ(second.dropped.size(), 1u);
  EXPECT_EQ(second.dropped[0].reason, GoalDropReason::kBlacklisted);
}

TEST_F(SceamStrategyTest, RegionBoundsTheGoals) {
  GoalPlanningOptions goals;
  goals.region = testing::Box(-1, -1, 8.1, 9);
  const Plan plan = Decide({}, Pose2{6, 4, 0}, goals);
  ASSERT_EQ(plan.goals.size(), 1u);
  EXPECT_LT(plan.goals[0].position.x(), 8.0);
  ASSERT_EQ(plan.dropped.size(), 1u);
  EXPECT_EQ(plan.dropped[0].reason, GoalDropReason::kOutsideRegion);
}

TEST_F(SceamStrategyTest, GoalsBehindAClosedWallAreUnreachable) {
  // Close the door in the grid only: the polygon map still shows both rooms.
  for (int y = grid_.CellAt({0, 3.4}).y; y <= grid_.CellAt({0, 4.6}).y; ++y) {
    for (int x = grid_.CellAt({7.95, 0}).x; x <= grid_.CellAt({8.25, 0}).x; ++x) {
      grid_.values[grid_.Index({x, y})] = kOccupiedCell;
    }
  }
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{6, 4, 0});
  EXPECT_TRUE(plan.goals.empty());
  EXPECT_TRUE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kNoReachableGoal);
  ASSERT_EQ(plan.dropped.size(), 1u);
  EXPECT_EQ(plan.dropped[0].reason, GoalDropReason::kUnreachable);
}

TEST_F(SceamStrategyTest, OrdersTheGoalsFromTheRobot) {
  // From room B the order starts with room B's own viewpoint.
  const Plan plan = Decide({}, Pose2{14, 4, 0});
  ASSERT_EQ(plan.goals.size(), 2u);
  EXPECT_GT(plan.goals[0].position.x(), 8.2);
  EXPECT_LT(plan.goals[1].position.x(), 8.0);
  EXPECT_TRUE(plan.order_proven_optimal);
  EXPECT_EQ(plan.order_method, OrderMethod::kHeldKarp);
}

// Unknown cells in the corner x, y in [x0, x0 + 1] x [y0, y0 + 1]: the polygon map still
// shows the whole room, the grid has a frontier there.
void HideCorner(PlanningGrid& grid, double x0, double y0) {
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Point2 center = grid.CellCenter({x, y});
      if (center.x() > x0 && center.x() < x0 + 1 && center.y() > y0 && center.y() < y0 + 1) {
        grid.values[grid.Index({x, y})] = kUnknownCell;
      }
    }
  }
}

TEST_F(SceamStrategyTest, AFrontierLeftBehindInAVisitedRoomJoinsTheTour) {
  HideCorner(grid_, 0.0, 7.0);   // room A, beside the goal the robot reached
  HideCorner(grid_, 15.2, 0.0);  // room B, near no goal reached: its viewpoint will show it
  state_.ReportReached(Point2{2, 5});
  const std::vector<Point2> nodes = testing::NodesAlong({1, 4}, {6, 4});
  CompletionOptions completion;
  completion.left_behind_radius_m = 3.0;
  const Plan plan = Decide(nodes, Pose2{2, 5, 0}, {}, completion);
  ASSERT_EQ(plan.goals.size(), 2u);
  // Room A's corner first, 2 m away, then room B: not room B and back.
  EXPECT_EQ(plan.goals[0].kind, GoalKind::kFrontier);
  EXPECT_LT((plan.goals[0].position - Point2(1, 7)).norm(), 0.8) << plan.goals[0].position;
  EXPECT_DOUBLE_EQ(plan.goals[0].arrival_radius_m, GoalCandidate{}.arrival_radius_m);
  EXPECT_EQ(plan.goals[1].kind, GoalKind::kViewpoint);
  EXPECT_GT(plan.goals[1].position.x(), 8.2);
  // Remembered like a frontier plan's goals, so that one that goes is recorded.
  ASSERT_EQ(state_.frontier_goals.size(), 1u);
  EXPECT_EQ(state_.frontier_goals[0], plan.goals[0].position);

  // Off, the corner waits for the completion, after room B.
  state_ = StrategyState{};
  state_.ReportReached(Point2{2, 5});
  const Plan without = Decide(nodes, Pose2{2, 5, 0});
  ASSERT_EQ(without.goals.size(), 1u);
  EXPECT_EQ(without.goals[0].kind, GoalKind::kViewpoint);
  EXPECT_TRUE(state_.frontier_goals.empty());
}

TEST_F(SceamStrategyTest, AFrontierNearAViewpointLeftIsLeftToThatViewpoint) {
  HideCorner(grid_, 10.5, 5.0);  // beside the robot, and 2 m from room B's viewpoint
  CompletionOptions completion;
  completion.left_behind_radius_m = 3.0;
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {6, 4}), Pose2{9.5, 6.5, 0}, {}, completion);
  ASSERT_EQ(plan.goals.size(), 1u);
  EXPECT_EQ(plan.goals[0].kind, GoalKind::kViewpoint);
  EXPECT_GT(plan.goals[0].position.x(), 8.2);
}

TEST(SceamMemoryTest, RadiusDecaysUntilACandidateRemains) {
  const std::vector<Point2> candidates{{0, 0}, {3, 0}};
  const std::vector<Point2> nodes{{1.5, 0}};
  StrategyState state;
  const SceamMemoryOptions options{
      .search_radius_m = 2.0, .radius_decay = 0.5, .min_search_radius_m = 0.5};
  const MemoryOutcome outcome = ApplySceamMemory(candidates, nodes, options, state);
  EXPECT_DOUBLE_EQ(outcome.search_radius_m, 1.0);
  EXPECT_EQ(outcome.remaining, (std::vector<std::size_t>{0, 1}));
  EXPECT_FALSE(outcome.exhausted);
  EXPECT_DOUBLE_EQ(*state.search_radius_m, 1.0);
  // The radius stays where it decayed to.
  EXPECT_EQ(ApplySceamMemory(candidates, std::vector<Point2>{{0.5, 0}}, options, state).remaining,
            std::vector<std::size_t>{1});
}

TEST(SceamMemoryTest, NoCandidatesLeaveTheRadiusAlone) {
  StrategyState state;
  const SceamMemoryOptions options{.radius_decay = 0.5, .min_search_radius_m = 0.1};
  const MemoryOutcome outcome = ApplySceamMemory({}, std::vector<Point2>{{0, 0}}, options, state);
  EXPECT_TRUE(outcome.exhausted);
  EXPECT_FALSE(state.search_radius_m.has_value());
}

}  // namespace
}  // namespace sceam
