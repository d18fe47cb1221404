#include "sceam/planning/traversability_grid.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sceam {
namespace {

TEST(TraversabilityGridTest, InflatesEveryOccupiedCellByTheRobotRadius) {
  // 3 m x 3 m free with a few occupied map cells; planned at 0.1 m with radius 0.25 m.
  PlanningGrid map = MakePlanningGrid(60, 60, 0.05, {-1.0, 2.0}, kFreeCell);
  const std::vector<GridCoord> walls{{30, 30}, {10, 45}, {11, 45}, {0, 0}, {59, 17}};
  for (const GridCoord& wall : walls) map.values[map.Index(wall)] = kOccupiedCell;
  const TraversabilityGrid grid(map, PathPlanningOptions{});
  ASSERT_EQ(grid.width(), 30);
  ASSERT_DOUBLE_EQ(grid.resolution(), 0.1);
  // The naive rule: blocked when holding a wall, or closer than 0.25 m to a wall's square.
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      bool blocked = false;
      for (const GridCoord& wall : walls) {
        blocked |= wall.x / 2 == x && wall.y / 2 == y;
        const Point2 gap =
            ((grid.CellCenter(GridCoord{x, y}) - map.CellCenter(wall)).cwiseAbs().array() - 0.025)
                .cwiseMax(0.0);
        blocked |= gap.norm() < 0.25 - 1e-9;
      }
      EXPECT_EQ(grid.IsTraversable(GridCoord{x, y}), !blocked) << x << ", " << y;
    }
  }
  EXPECT_TRUE(grid.IsOccupied(GridCoord{15, 15}));
  EXPECT_FALSE(grid.IsOccupied(GridCoord{15, 16}));
}

TEST(TraversabilityGridTest, CoarseCellsTakeTheWorstOfTheirMapCells) {
  PlanningGrid map = MakePlanningGrid(4, 2, 0.05, {0.0, 0.0}, kUnknownCell);
  map.values[map.Index({0, 0})] = kFreeCell;  // coarse (0, 0): one open, three unknown
  map.values[map.Index({2, 0})] = kFreeCell;  // coarse (1, 0): one open, one occupied
  map.values[map.Index({3, 1})] = kOccupiedCell;
  PathPlanningOptions options;
  options.robot_radius_m = 0.0;
  const TraversabilityGrid grid(map, options);
  ASSERT_EQ(grid.width(), 2);
  ASSERT_EQ(grid.height(), 1);
  EXPECT_TRUE(grid.IsTraversable(GridCoord{0, 0}));
  EXPECT_FALSE(grid.IsTraversable(GridCoord{1, 0}));
  EXPECT_TRUE(grid.IsOccupied(GridCoord{1, 0}));
}

TEST(TraversabilityGridTest, UnknownCellsAreBlockedUnlessAllowed) {
  const PlanningGrid map = MakePlanningGrid(10, 10, 0.1, {0.0, 0.0}, kUnknownCell);
  PathPlanningOptions options;
  EXPECT_FALSE(TraversabilityGrid(map, options).IsTraversable(GridCoord{5, 5}));
  options.unknown_is_traversable = true;
  EXPECT_TRUE(TraversabilityGrid(map, options).IsTraversable(GridCoord{5, 5}));
}

TEST(TraversabilityGridTest, NearestTraversableCellWithinARadius) {
  PlanningGrid map = MakePlanningGrid(40, 40, 0.1, {0.0, 0.0}, kFreeCell);
  for (int y = 0; y < 40; ++y) map.values[map.Index({20, y})] = kOccupiedCell;
  const TraversabilityGrid grid(map, PathPlanningOptions{});
  // On the wall at x = 2.05: the nearest cell clear of the 0.25 m inflation is 0.3 m away.
  const std::optional<int> cell = grid.NearestTraversable({2.05, 1.05}, 0.5);
  ASSERT_TRUE(cell.has_value());
  EXPECT_NEAR((grid.CellCenter(*cell) - Point2(2.05, 1.05)).norm(), 0.3, 1e-9);
  EXPECT_FALSE(grid.NearestTraversable({2.05, 1.05}, 0.2).has_value());
  EXPECT_FALSE(grid.NearestTraversable({-5.0, -5.0}, 0.5).has_value());
}

}  // namespace
}  // namespace sceam
