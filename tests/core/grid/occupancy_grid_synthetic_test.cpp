// The grid against ground truth: a run through the synthetic house with exact poses.
#include <gtest/gtest.h>

#include "../scan/synthetic_world.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/grid/occupancy_grid.hpp"
#include "sceam/grid/ray_casting.hpp"

namespace sceam {
namespace {

class OccupancyGridSyntheticTest : public ::testing::Test {
 protected:
  // True when the cell's square touches a wall or lies outside the free space.
  static bool TrulyOccupied(const OccupancyGrid& grid, const MultiPolygon& world,
                            const PolygonContainment& inside, const CellIndex& cell) {
    if (!inside.Contains(grid.CellCenter(cell))) return true;
    bool touches = false;
    const double res = grid.resolution();
    ForEachEdge(world, [&](const Point2& a, const Point2& b) {
      // The edge in the cell's own unit square.
      double x0 = a.x() / res - cell.x, y0 = a.y() / res - cell.y;
      double x1 = b.x() / res - cell.x, y1 = b.y() / res - cell.y;
      bool end_clipped = false;
      if (ClipSegment(1.0, 1.0, x0, y0, x1, y1, end_clipped)) touches = true;
    });
    return touches;
  }
};

TEST_F(OccupancyGridSyntheticTest, ObservedCellsMatchTheHouse) {
  const Point2 offset(0.0137, 0.0213);
  const MultiPolygon world = testing::Translated(testing::HouseFreeSpace(), offset);
  const PolygonContainment inside(world);
  OccupancyGrid grid;
  SeededGaussian noise(11);
  std::uint64_t seq = 0;
  for (const Pose2& pose : testing::Translated(testing::HouseLoop(), offset)) {
    ASSERT_TRUE(
        grid.Insert(testing::CastScan(world, pose, testing::ScanSpec{}, noise, ++seq), pose));
  }

  std::size_t free_cells = 0, free_observed = 0, observed = 0, right = 0;
  const CellIndex lo = grid.CellAt(offset), hi = grid.CellAt(offset + Point2(12.0, 8.0));
  for (int y = lo.y - 2; y <= hi.y + 2; ++y) {
    for (int x = lo.x - 2; x <= hi.x + 2; ++x) {
      const CellIndex cell{x, y};
      const bool occupied = TrulyOccupied(grid, world, inside, cell);
      const float log_odds = grid.LogOdds(cell);
      const bool seen = !std::isnan(log_odds);
      if (!occupied) {
        ++free_cells;
        free_observed += seen;
      }
      if (!seen) continue;
      ++observed;
      right += occupied ? log_odds > 0.0f : log_odds < 0.0f;
    }
  }
  const double coverage = static_cast<double>(free_observed) / static_cast<double>(free_cells);
  const double accuracy = static_cast<double>(right) / static_cast<double>(observed);
  EXPECT_GE(coverage, 0.90);
  EXPECT_GE(accuracy, 0.98);
  RecordProperty("coverage", std::to_string(coverage));
  RecordProperty("accuracy", std::to_string(accuracy));
  std::printf("coverage %.4f accuracy %.4f of %zu observed cells\n", coverage, accuracy, observed);
}

}  // namespace
}  // namespace sceam
