#include "sceam/grid/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sceam/grid/frontier_cells.hpp"
#include "sceam/grid/map_server_export.hpp"

namespace sceam {
namespace {

class OccupancyGridTest : public ::testing::Test {
 protected:
  // One beam straight ahead.
  static LaserScan OneBeam(float range) {
    LaserScan scan;
    scan.angle_min_rad = scan.angle_max_rad = 0.0;
    scan.angle_increment_rad = 0.01;
    scan.range_max_m = 30.0;
    scan.ranges = {range};
    return scan;
  }
  // A full turn of beams, all at the same range.
  static LaserScan Circle(float range, int beams = 720) {
    LaserScan scan;
    scan.angle_min_rad = -std::numbers::pi;
    scan.angle_increment_rad = 2.0 * std::numbers::pi / beams;
    scan.angle_max_rad = scan.BeamAngle(beams - 1);
    scan.range_max_m = 30.0;
    scan.ranges.assign(beams, range);
    return scan;
  }
};

TEST_F(OccupancyGridTest, BeamClearsItsPathAndMarksItsEnd) {
  OccupancyGrid grid;
  ASSERT_TRUE(grid.Insert(OneBeam(1.0f), {0.025, 0.025, 0.0}));
  for (int x = 0; x < 20; ++x) {
    EXPECT_FLOAT_EQ(grid.LogOdds({x, 0}), -0.4f) << x;
  }
  EXPECT_FLOAT_EQ(grid.LogOdds({20, 0}), 0.85f);
  EXPECT_TRUE(std::isnan(grid.LogOdds({21, 0})));
  EXPECT_TRUE(std::isnan(grid.LogOdds({5, 1})));
  EXPECT_FALSE(grid.Probability({5, 1}).has_value());
  EXPECT_NEAR(*grid.Probability({20, 0}), 0.7, 1e-3);  // 0.85 is logit(0.7) rounded
  EXPECT_EQ(grid.ObservedCells(), 21u);
}

TEST_F(OccupancyGridTest, ClampsAndUpdatesEachCellOncePerScan) {
  OccupancyGrid grid;
  // 720 beams all pass through the sensor's cell: it still gets one miss per scan.
  ASSERT_TRUE(grid.Insert(Circle(2.0f), {0.0, 0.0, 0.0}));
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({0.01, 0.01})), -0.4f);
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(grid.Insert(Circle(2.0f), {0.0, 0.0, 0.0}));
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({0.01, 0.01})), -2.0f);
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({1.0, 0.5})), -2.0f);
  float highest = -10.0f;
  for (const float value : grid.LogOddsValues()) {
    if (!std::isnan(value)) highest = std::max(highest, value);
  }
  EXPECT_FLOAT_EQ(highest, 3.5f);
}

TEST_F(OccupancyGridTest, GrowsWithoutMovingCells) {
  OccupancyGrid grid;
  ASSERT_TRUE(grid.Insert(OneBeam(1.0f), {0.0, 0.0, 0.0}));
  const float before = grid.LogOdds({10, 0});
  const int width_before = grid.width();
  ASSERT_TRUE(grid.Insert(OneBeam(5.01f), {-30.0, 20.025, std::numbers::pi}));
  EXPECT_GT(grid.width(), width_before);
  EXPECT_FLOAT_EQ(grid.LogOdds({10, 0}), before);
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({-35.01, 20.025})), 0.85f);
  const BoundingBox extent = grid.Extent();
  EXPECT_LE(extent.min.x(), -35.01);
  EXPECT_GE(extent.max.x(), 1.0);
}

TEST_F(OccupancyGridTest, RefusesToGrowBeyondItsCapAndChangesNothing) {
  OccupancyGridOptions options;
  options.max_cells = 200 * 200;
  OccupancyGrid grid(options);
  ASSERT_TRUE(grid.Insert(OneBeam(1.0f), {0.0, 0.0, 0.0}));
  const std::size_t observed = grid.ObservedCells();
  const Result<Valid> result = grid.Insert(OneBeam(20.0f), {0.0, 0.0, 0.0});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().field, "ranges");
  EXPECT_EQ(grid.ObservedCells(), observed);
  EXPECT_FALSE(grid.CanInsert(OneBeam(20.0f), {0.0, 0.0, 0.0}));
}

TEST_F(OccupancyGridTest, RegionClipsRays) {
  OccupancyGridOptions options;
  options.region = BoundingBox{{0.0, 0.0}, {1.0, 1.0}};
  OccupancyGrid grid(options);
  EXPECT_EQ(grid.width(), 20);
  ASSERT_TRUE(grid.Insert(OneBeam(3.0f), {-1.0, 0.5, 0.0}));
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({0.5, 0.5})), -0.4f);
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({0.99, 0.5})), -0.4f);  // the hit is outside
  EXPECT_EQ(grid.width(), 20);
}

TEST_F(OccupancyGridTest, NoReturnsClearOnlyWhenAsked) {
  LaserScan scan = OneBeam(kNoReturn);
  scan.range_max_m = 2.0;
  OccupancyGrid quiet;
  ASSERT_TRUE(quiet.Insert(scan, {0.025, 0.025, 0.0}));
  EXPECT_EQ(quiet.ObservedCells(), 0u);
  OccupancyGridOptions options;
  options.no_return_clears = true;
  OccupancyGrid clearing(options);
  ASSERT_TRUE(clearing.Insert(scan, {0.025, 0.025, 0.0}));
  EXPECT_EQ(clearing.ObservedCells(), 41u);  // cells 0..40, none of them a hit
  EXPECT_FLOAT_EQ(clearing.LogOdds({40, 0}), -0.4f);
}

TEST_F(OccupancyGridTest, AFanOfNoReturnsClearsALoneOneDoesNot) {
  // Beams 1..3 of five straight-ish beams return nothing: beam 2, with no-return
  // neighbours on both sides, looks through a door; beams 1 and 3 border a return.
  LaserScan scan;
  scan.angle_increment_rad = 0.001;
  scan.angle_min_rad = -2 * scan.angle_increment_rad;
  scan.angle_max_rad = 2 * scan.angle_increment_rad;
  scan.range_max_m = 30.0;
  scan.ranges = {1.0f, kNoReturn, kNoReturn, kNoReturn, 1.0f};
  OccupancyGridOptions options;
  options.no_return_clear_m = 2.0;
  OccupancyGrid grid(options);
  ASSERT_TRUE(grid.Insert(scan, {0.025, 0.025, 0.0}));
  EXPECT_FLOAT_EQ(grid.LogOdds(grid.CellAt({1.9, 0.025})), -0.4f);
  EXPECT_TRUE(std::isnan(grid.LogOdds(grid.CellAt({2.2, 0.025}))));  // not the full 30 m

  // The same scan with beam 2 returning: beams 1 and 3 are lone dropouts.
  scan.ranges[2] = 1.0f;
  OccupancyGrid lone(options);
  ASSERT_TRUE(lone.Insert(scan, {0.025, 0.025, 0.0}));
  EXPECT_TRUE(std::isnan(lone.LogOdds(lone.CellAt({1.5, 0.025}))));
  EXPECT_GT(lone.LogOdds(lone.CellAt({1.03, 0.025})), 0.0f);  // the returns still hit

  // 0 turns the fan off.
  scan.ranges[2] = kNoReturn;
  options.no_return_clear_m = 0.0;
  OccupancyGrid off(options);
  ASSERT_TRUE(off.Insert(scan, {0.025, 0.025, 0.0}));
  EXPECT_TRUE(std::isnan(off.LogOdds(off.CellAt({1.5, 0.025}))));
}

TEST_F(OccupancyGridTest, ExportsRosValuesPgmAndYaml) {
  OccupancyGridOptions options;
  options.region = BoundingBox{{-0.5, -0.5}, {0.5, 1.0}};  // 20 x 30 cells
  OccupancyGrid grid(options);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(grid.Insert(OneBeam(0.5f), {-0.425, 0.825, 0.0}));
  const std::vector<std::int8_t> values = grid.RosValues();
  ASSERT_EQ(values.size(), 600u);
  const CellIndex free_cell = grid.CellAt({-0.2, 0.825});
  const CellIndex hit_cell = grid.CellAt({0.075, 0.825});
  const auto at = [&](const CellIndex& c) {
    return values[(c.y - grid.origin().y) * grid.width() + (c.x - grid.origin().x)];
  };
  EXPECT_EQ(at(free_cell), 12);  // p = 1 / (1 + e^2)
  EXPECT_EQ(at(hit_cell), 97);
  EXPECT_EQ(values[0], -1);

  const MapServerFiles files = ToMapServer(grid, "map.pgm");
  const std::string header = "P5\n# CREATOR: sceam 0.050000 m/pix\n20 30\n255\n";
  ASSERT_EQ(files.pgm.size(), header.size() + 600);
  EXPECT_EQ(files.pgm.substr(0, header.size()), header);
  // Row 0 of the image is the top of the map: y = 0.825 lies in grid row 26, image row 3.
  const auto pixel = [&](int row, int column) {
    return static_cast<unsigned char>(files.pgm[header.size() + row * 20 + column]);
  };
  const int image_row = grid.height() - 1 - (free_cell.y - grid.origin().y);
  EXPECT_EQ(image_row, 3);
  EXPECT_EQ(pixel(image_row, free_cell.x - grid.origin().x), 254);
  EXPECT_EQ(pixel(image_row, hit_cell.x - grid.origin().x), 0);
  EXPECT_EQ(pixel(0, 0), 205);
  EXPECT_EQ(files.yaml,
            "image: map.pgm\nresolution: 0.050000\norigin: [-0.500000, -0.500000, 0.000000]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

// The sim writes a run's final map from its snapshot: the same files as the live grid's,
// the percentages thresholded as map_saver does.
TEST(MapServerExportTest, ASnapshotExportsByMapSaverThresholds) {
  PlanningGrid grid = MakePlanningGrid(3, 2, 0.1, {-1.5, 2.25}, kUnknownCell);
  grid.values = {-1, 0, 19, 20, 64, 65};  // row 0 (the bottom), then row 1
  const MapServerFiles files = ToMapServer(grid, "map.pgm");
  const std::string header = "P5\n# CREATOR: sceam 0.100000 m/pix\n3 2\n255\n";
  ASSERT_EQ(files.pgm.substr(0, header.size()), header);
  const std::string pixels = files.pgm.substr(header.size());
  const std::string top_row_first = {'\xCD', '\xCD', '\x00', '\xCD', '\xFE', '\xFE'};
  EXPECT_EQ(pixels, top_row_first);
  EXPECT_EQ(files.yaml,
            "image: map.pgm\nresolution: 0.100000\norigin: [-1.500000, 2.250000, 0.000000]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

TEST_F(OccupancyGridTest, FreeAreaAndFrontiers) {
  OccupancyGridOptions options;
  options.region = BoundingBox{{0.0, 0.0}, {1.0, 1.0}};
  OccupancyGrid grid(options);
  // One miss gives p = 0.40, not yet free; four give p = 0.12.
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(grid.Insert(OneBeam(0.5f), {0.025, 0.525, 0.0}));
  EXPECT_NEAR(grid.FreeAreaM2(), 10 * 0.05 * 0.05, 1e-12);
  const std::vector<CellIndex> frontier = FrontierCells(grid);
  // Every free cell of a one-cell-wide corridor borders unknown space.
  EXPECT_EQ(frontier.size(), 10u);
  EXPECT_EQ(frontier.front(), (CellIndex{0, 10}));
}

}  // namespace
}  // namespace sceam
