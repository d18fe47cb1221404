#include "sceam/frontier/wavefront_frontier_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>

namespace sceam {
namespace {

using CellSet = std::set<std::pair<int, int>>;

class WavefrontFrontierDetectorTest : public ::testing::Test {
 protected:
  // '.' free ('R' marks the robot), '#' occupied, '?' unknown, 'o' uncertain (p = 0.4,
  // still open); the first
  // row of text is the top row of the grid. Cells are 0.1 m.
  static PlanningGrid Parse(const std::vector<std::string>& rows) {
    const int height = static_cast<int>(rows.size());
    const int width = static_cast<int>(rows.front().size());
    PlanningGrid grid = MakePlanningGrid(width, height, 0.1, {0.0, 0.0}, kUnknownCell);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const char c = rows[height - 1 - y][x];
        grid.values[grid.Index({x, y})] = c == '.' || c == 'R' ? kFreeCell
                                          : c == '#'           ? kOccupiedCell
                                          : c == 'o'           ? std::int8_t{40}
                                                               : kUnknownCell;
      }
    }
    return grid;
  }

  // The naive answer: scan every cell for frontier-ness, flood the robot's component by
  // repeated sweeps, and group 8-connected by repeated label propagation.
  static std::set<CellSet> Naive(const PlanningGrid& grid, GridCoord robot, double min_size_m) {
    const CellThresholds thresholds;
    auto open = [&](int x, int y) { return thresholds.IsOpen(grid.At({x, y})); };
    std::vector<int> reached(grid.values.size(), 0);
    reached[grid.Index(robot)] = 1;
    for (bool changed = true; changed;) {
      changed = false;
      for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) {
          if (reached[grid.Index({x, y})] || !open(x, y)) continue;
          for (const GridCoord n : {GridCoord{x + 1, y}, GridCoord{x - 1, y}, GridCoord{x, y + 1},
                                    GridCoord{x, y - 1}}) {
            if (grid.Contains(n) && reached[grid.Index(n)]) {
              reached[grid.Index({x, y})] = 1;
              changed = true;
              break;
            }
          }
        }
      }
    }
    auto frontier = [&](int x, int y) {
      if (!grid.Contains({x, y}) || !reached[grid.Index({x, y})]) return false;
      // Only surely free cells (one miss and no hit, or better) border the unknown.
      if (grid.At({x, y}) >= FrontierDetectionOptions{}.free_below * 100.0) return false;
      return grid.At({x + 1, y}) < 0 || grid.At({x - 1, y}) < 0 || grid.At({x, y + 1}) < 0 ||
             grid.At({x, y - 1}) < 0;
    };
    std::vector<int> label(grid.values.size(), -1);
    for (std::size_t i = 0; i < label.size(); ++i) {
      if (frontier(static_cast<int>(i) % grid.width, static_cast<int>(i) / grid.width))
        label[i] = static_cast<int>(i);
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) {
          int& mine = label[grid.Index({x, y})];
          if (mine < 0) continue;
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const GridCoord n{x + dx, y + dy};
              if (!grid.Contains(n) || label[grid.Index(n)] < 0 || label[grid.Index(n)] >= mine)
                continue;
              mine = label[grid.Index(n)];
              changed = true;
            }
          }
        }
      }
    }
    std::map<int, CellSet> groups;
    for (std::size_t i = 0; i < label.size(); ++i) {
      if (label[i] >= 0)
        groups[label[i]].insert(
            {static_cast<int>(i) % grid.width, static_cast<int>(i) / grid.width});
    }
    std::set<CellSet> result;
    for (const auto& [id, cells] : groups) {
      if (static_cast<double>(cells.size()) * grid.resolution_m >= min_size_m) result.insert(cells);
    }
    return result;
  }

  static std::set<CellSet> Detected(const std::vector<Frontier>& frontiers) {
    std::set<CellSet> result;
    for (const Frontier& frontier : frontiers) {
      CellSet cells;
      for (const GridCoord& cell : frontier.cells) cells.insert({cell.x, cell.y});
      result.insert(cells);
    }
    return result;
  }

  static FrontierDetectionOptions Options(double min_size_m) {
    FrontierDetectionOptions options;
    options.min_frontier_size_m = min_size_m;
    return options;
  }
};

TEST_F(WavefrontFrontierDetectorTest, HandMadeGridMatchesTheNaiveScan) {
  const PlanningGrid grid = Parse({
      "??????????????",
      "?.....#???????",
      "?.....#..o.???",
      "?..R..#.......",
      "?.............",
      "?.....########",
      "?.....#??.??..",
      "#######???????",
  });
  const GridCoord robot{3, 4};
  WavefrontFrontierDetector detector(Options(0.0));
  const std::vector<Frontier> frontiers = detector.Detect(grid, grid.CellCenter(robot));
  EXPECT_EQ(Detected(frontiers), Naive(grid, robot, 0.0));
  // The pocket below the long wall (x >= 7, y <= 1) cannot be reached.
  EXPECT_FALSE(frontiers.empty());
  for (const Frontier& frontier : frontiers) {
    for (const GridCoord& cell : frontier.cells) EXPECT_FALSE(cell.x >= 7 && cell.y <= 1);
  }
}

TEST_F(WavefrontFrontierDetectorTest, ShortFrontiersAreDropped) {
  const PlanningGrid grid = Parse({
      "#######",
      "#.....?",
      "#.....#",
      "#.....#",
      "#.?...#",
      "#######",
  });
  // One unknown cell inside (4 frontier cells around it) and one at the right edge (1).
  WavefrontFrontierDetector detector(Options(0.25));
  const std::vector<Frontier> frontiers = detector.Detect(grid, grid.CellCenter({3, 3}));
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_NEAR(frontiers[0].size_m, 0.3, 1e-12);  // (1,1) and (3,1) and (2,2): 3 cells
  EXPECT_EQ(Detected(frontiers), Naive(grid, {3, 3}, 0.25));
}

TEST_F(WavefrontFrontierDetectorTest, FullyKnownMapHasNoFrontier) {
  const PlanningGrid grid = Parse({"#####", "#...#", "#...#", "#####"});
  WavefrontFrontierDetector detector(Options(0.0));
  EXPECT_TRUE(detector.Detect(grid, grid.CellCenter({2, 1})).empty());
}

TEST_F(WavefrontFrontierDetectorTest, RandomGridsMatchTheNaiveScan) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 random(seed);
    PlanningGrid grid = MakePlanningGrid(30, 20, 0.1, {0.0, 0.0}, kFreeCell);
    for (std::int8_t& value : grid.values) {
      const auto r = random() % 10;
      value = r < 2 ? kOccupiedCell : r < 3 ? kUnknownCell : r < 4 ? std::int8_t{45} : kFreeCell;
    }
    const GridCoord robot{15, 10};
    grid.values[grid.Index(robot)] = kFreeCell;
    for (double min_size : {0.0, 0.3}) {
      WavefrontFrontierDetector detector(Options(min_size));
      const std::vector<Frontier> frontiers = detector.Detect(grid, grid.CellCenter(robot));
      EXPECT_EQ(Detected(frontiers), Naive(grid, robot, min_size)) << "seed " << seed;
      for (const Frontier& frontier : frontiers) {
        const auto has = [&](GridCoord c) {
          return std::find(frontier.cells.begin(), frontier.cells.end(), c) != frontier.cells.end();
        };
        EXPECT_TRUE(has(frontier.closest));
        EXPECT_TRUE(has(frontier.middle));
      }
    }
  }
}

TEST_F(WavefrontFrontierDetectorTest, StartsFromTheNearestOpenCellWhenOnAWall) {
  const PlanningGrid grid = Parse({"?????", "?...?", "?.#.?", "?...?", "?????"});
  WavefrontFrontierDetector detector(Options(0.0));
  EXPECT_EQ(detector.Detect(grid, grid.CellCenter({2, 2})).size(), 1u);
}

}  // namespace
}  // namespace sceam
