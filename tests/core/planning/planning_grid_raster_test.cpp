#include <gtest/gtest.h>

#include "sceam/grid/grid_raster.hpp"
#include "sceam/grid/planning_grid_from_occupancy.hpp"

namespace sceam {
namespace {

TEST(GridRasterTest, FloorPlanIsFreeInsideAndOccupiedOnAndOutsideItsWalls) {
  // A 2 m x 1 m room with a 0.4 m pillar.
  const MultiPolygon plan{Polygon{Ring{{0, 0}, {2, 0}, {2, 1}, {0, 1}},
                                  {Ring{{0.8, 0.3}, {0.8, 0.7}, {1.2, 0.7}, {1.2, 0.3}}}}};
  const PlanningGrid grid = RasterizeFloorPlan(plan, 0.1, 0.2);
  EXPECT_NEAR(grid.origin.x(), -0.2, 1e-12);
  EXPECT_NEAR(grid.origin.y(), -0.2, 1e-12);
  EXPECT_GE(grid.Extent().max.x(), 2.2 - 1e-9);
  EXPECT_GE(grid.Extent().max.y(), 1.2 - 1e-9);
  EXPECT_LT(grid.Extent().max.x(), 2.2 + 0.1 + 1e-9);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Point2 c = grid.CellCenter({x, y});
      const bool in_room = c.x() > 0.0 && c.x() < 2.0 && c.y() > 0.0 && c.y() < 1.0;
      const bool in_pillar = c.x() > 0.8 && c.x() < 1.2 && c.y() > 0.3 && c.y() < 0.7;
      EXPECT_EQ(grid.At({x, y}), in_room && !in_pillar ? kFreeCell : kOccupiedCell)
          << c.transpose();
    }
  }
}

TEST(GridRasterTest, WallThinnerThanACellStillBlocks) {
  // A 4 cm partition between cell centres 0.95 and 1.05: no centre lies inside it.
  const MultiPolygon plan{Polygon{Ring{{0, 0}, {2, 0}, {2, 1}, {0, 1}},
                                  {Ring{{0.97, 0.2}, {0.97, 0.8}, {1.01, 0.8}, {1.01, 0.2}}}}};
  const PlanningGrid grid = RasterizeFloorPlan(plan, 0.1);
  EXPECT_EQ(grid.At(grid.CellAt({0.95, 0.5})), kOccupiedCell);
  EXPECT_EQ(grid.At(grid.CellAt({1.05, 0.5})), kOccupiedCell);
  EXPECT_EQ(grid.At(grid.CellAt({0.85, 0.5})), kFreeCell);
  EXPECT_EQ(grid.At(grid.CellAt({1.15, 0.5})), kFreeCell);
}

TEST(GridRasterTest, FillOutsideHidesTheRest) {
  const MultiPolygon plan{Polygon{Ring{{0, 0}, {4, 0}, {4, 2}, {0, 2}}, {}}};
  PlanningGrid grid = RasterizeFloorPlan(plan, 0.1);
  FillOutside(grid, {Polygon{Ring{{-1, -1}, {2, -1}, {2, 3}, {-1, 3}}, {}}}, kUnknownCell);
  EXPECT_EQ(grid.At(grid.CellAt({1.0, 1.0})), kFreeCell);
  EXPECT_EQ(grid.At(grid.CellAt({3.0, 1.0})), kUnknownCell);
  EXPECT_EQ(grid.At(grid.CellAt({-0.15, 1.0})), kOccupiedCell);
}

TEST(GridRasterTest, SnapshotOfAnOccupancyGrid) {
  OccupancyGrid live;
  LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_max_rad = 0.0;
  scan.angle_increment_rad = 0.01;
  scan.range_min_m = 0.1;
  scan.range_max_m = 10.0;
  scan.ranges = {2.0f};
  ASSERT_TRUE(live.Insert(scan, Pose2{0.0, 0.0, 0.0}).ok());
  const PlanningGrid snapshot = FromOccupancyGrid(live);
  EXPECT_EQ(snapshot.width, live.width());
  EXPECT_EQ(snapshot.height, live.height());
  EXPECT_EQ(snapshot.values, live.RosValues());
  EXPECT_EQ(snapshot.origin, live.OriginM());
  const Point2 hit(2.0, 0.0);
  const std::optional<double> p = live.Probability(live.CellAt(hit));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(snapshot.At(snapshot.CellAt(hit)), static_cast<std::int8_t>(std::lround(100 * *p)));
}

}  // namespace
}  // namespace sceam
