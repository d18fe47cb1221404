#include "sceam/exploration/isceam_strategy.hpp"

#include <gtest/gtest.h>

#include "decision_fixtures.hpp"
#include "sceam/exploration/sceam_strategy.hpp"

namespace sceam {
namespace {

class IsceamStrategyTest : public ::testing::Test {
 protected:
  IsceamStrategyTest() : plan_(testing::TwoRooms()), grid_(RasterizeFloorPlan(plan_, 0.05)) {}

  // Room B seen only once: its free cells are uncertain (p = 0.4).
  void MakeRoomBUncertain() {
    for (int y = 0; y < grid_.height; ++y) {
      for (int x = 0; x < grid_.width; ++x) {
        std::int8_t& value = grid_.values[grid_.Index({x, y})];
        if (value == kFreeCell && grid_.CellCenter({x, y}).x() > 8.2) value = 40;
      }
    }
  }

  Plan Decide(const std::vector<Point2>& nodes, const Pose2& robot) {
    const IsceamStrategy strategy(ViewpointOptions::Defaults(), SceamMemoryOptions{},
                                  IsceamOptions{}, GoalPlanningOptions{});
    return strategy.Decide(MapView{plan_, grid_, nodes}, robot, state_);
  }

  MultiPolygon plan_;
  PlanningGrid grid_;
  StrategyState state_;
};

TEST_F(IsceamStrategyTest, InformativeMeshRisesOverUncertainCells) {
  MakeRoomBUncertain();
  const Plan plan = Decide({}, Pose2{4, 4, 0});
  ASSERT_TRUE(plan.informative_mesh.has_value());
  ASSERT_TRUE(plan.combined_mesh.has_value());
  const Mesh& informative = *plan.informative_mesh;
  auto at = [&](const Mesh& mesh, const Point2& p) {
    const int col =
        static_cast<int>(std::lround((p.x() - mesh.grid.box.min.x()) / mesh.grid.CellWidth()));
    const int row =
        static_cast<int>(std::lround((p.y() - mesh.grid.box.min.y()) / mesh.grid.CellHeight()));
    return mesh.mean(row, col);
  };
  EXPECT_GT(at(informative, {12, 4}), 0.3f);
  EXPECT_LT(at(informative, {2, 4}), 0.1f);
  EXPECT_GT(at(*plan.combined_mesh, {12, 4}), at(*plan.combined_mesh, {4, 4}));
  // Combined peaks fall back onto the visibility viewpoints of both rooms; room B's scores higher.
  ASSERT_EQ(plan.goals.size(), 2u);
  const PlannedGoal& b = plan.goals[0].position.x() > 8.2 ? plan.goals[0] : plan.goals[1];
  const PlannedGoal& a = plan.goals[0].position.x() > 8.2 ? plan.goals[1] : plan.goals[0];
  EXPECT_LT(a.position.x(), 8.0);
  EXPECT_GT(b.score, a.score);
  for (const PlannedGoal& goal : plan.goals) {
    bool on_viewpoint = false;
    for (const Point2& viewpoint : plan.candidates)
      on_viewpoint |= (viewpoint - goal.requested).norm() < 1e-9;
    EXPECT_TRUE(on_viewpoint);
  }
}

TEST_F(IsceamStrategyTest, WithoutUncertainCellsTheGoalsAreSceams) {
  const Plan isceam = Decide({}, Pose2{4, 4, 0});
  EXPECT_FALSE(isceam.informative_mesh.has_value());
  StrategyState sceam_state;
  const Plan sceam =
      SceamStrategy(ViewpointOptions::Defaults(), SceamMemoryOptions{}, GoalPlanningOptions{})
          .Decide(MapView{plan_, grid_, {}}, Pose2{4, 4, 0}, sceam_state);
  ASSERT_EQ(isceam.goals.size(), sceam.goals.size());
  for (std::size_t i = 0; i < sceam.goals.size(); ++i) {
    EXPECT_EQ(isceam.goals[i].position, sceam.goals[i].position);
  }
}

TEST_F(IsceamStrategyTest, SameTrajectoryRuleForDone) {
  MakeRoomBUncertain();
  const Plan plan = Decide(testing::NodesAlong({1, 4}, {15, 4}), Pose2{15, 4, 0});
  EXPECT_TRUE(plan.done);
  EXPECT_EQ(plan.status, PlanStatus::kExplored);
}

TEST(IsceamMeshesTest, CombinedMeshIsNormalisedAndThresholded) {
  Mesh visibility;
  visibility.grid = MeshGrid{BoundingBox{{0, 0}, {3, 0}}, 4, 1};
  visibility.mean = MeshValues(1, 4);
  visibility.mean << 0.0f, 1.0f, 2.0f, 4.0f;
  visibility.inside = MeshMask::Constant(1, 4, true);
  Mesh informative = visibility;
  informative.mean << 4.0f, 2.0f, 0.0f, 0.0f;
  const Mesh combined = CombinedMesh(visibility, &informative, 1.0, 0.3);
  // normalised: (0, .25, .5, 1) + (1, .5, 0, 0) = (1, .75, .5, 1), normalised again
  // (0.5 → 0, 0.75 → 0.5, 1 → 1), then cells below 0.3 set to 0.
  EXPECT_FLOAT_EQ(combined.mean(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(combined.mean(0, 1), 0.5f);
  EXPECT_FLOAT_EQ(combined.mean(0, 2), 0.0f);
  EXPECT_FLOAT_EQ(combined.mean(0, 3), 1.0f);
}

}  // namespace
}  // namespace sceam
