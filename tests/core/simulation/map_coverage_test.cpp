#include "sceam/simulation/map_coverage.hpp"

#include <gtest/gtest.h>

#include "sceam/grid/grid_raster.hpp"
#include "simulation_test_plans.hpp"

namespace sceam {
namespace {

TEST(MapCoverageTest, ThePlanItselfCoversEverythingWithNothingFalse) {
  const MultiPolygon plan = testing::TwoRoomPlan();
  const MapCoverage coverage = ComputeMapCoverage(plan, RasterizeFloorPlan(plan, 0.05, 1.0));
  EXPECT_GT(coverage.true_free_cells, 0u);
  EXPECT_DOUBLE_EQ(coverage.ExploredFraction(), 1.0);
  EXPECT_DOUBLE_EQ(coverage.FalseFreePercent(), 0.0);
}

TEST(MapCoverageTest, HalfAMapCoversHalfAndFreeOutsideIsFalse) {
  const MultiPolygon square = testing::SquareRoom(4.0);
  // A map one cell wider than the square on the right, whose left half is unknown.
  PlanningGrid map = MakePlanningGrid(81, 80, 0.05, {0.0, 0.0}, kFreeCell);
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 40; ++x) map.values[map.Index({x, y})] = kUnknownCell;
  }
  const MapCoverage coverage = ComputeMapCoverage(square, map);
  // True free cells: all 80 x 80 inside (walls on cell borders fall in the outer cells);
  // explored: those with x in [40, 80).
  EXPECT_EQ(coverage.true_free_cells, 80u * 80u);
  EXPECT_EQ(coverage.explored_cells, 40u * 80u);
  EXPECT_EQ(coverage.marked_free_cells, 41u * 80u);
  EXPECT_EQ(coverage.false_free_cells, 80u);  // the column beyond x = 4
}

TEST(MapCoverageTest, AnExplorableMaskCountsWhatWasExploredOfIt) {
  const MultiPolygon square = testing::SquareRoom(4.0);
  PlanningGrid map = MakePlanningGrid(80, 80, 0.05, {0.0, 0.0}, kFreeCell);
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 40; ++x) map.values[map.Index({x, y})] = kUnknownCell;
  }
  // Explorable: the left three quarters of the square (x < 3 m).
  const PlanningGrid truth = CoverageTruth(square, 0.05);
  std::vector<std::uint8_t> explorable(truth.values.size(), 0);
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      if (truth.CellCenter({x, y}).x() < 3.0) explorable[truth.Index({x, y})] = 1;
    }
  }
  const MapCoverage coverage = ComputeMapCoverage(square, map, {}, explorable);
  EXPECT_EQ(coverage.explorable_cells, 60u * 80u);  // free cells only: the walls are not
  EXPECT_EQ(coverage.explored_explorable_cells, 20u * 80u);
  EXPECT_DOUBLE_EQ(coverage.ExplorableFraction(), 0.75);
  EXPECT_DOUBLE_EQ(coverage.ExploredOfExplorable(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(coverage.ExploredFraction(), 0.5);
}

}  // namespace
}  // namespace sceam
