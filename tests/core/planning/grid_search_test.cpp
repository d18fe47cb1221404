#include "sceam/planning/grid_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "sceam/planning/geodesic_distances.hpp"

namespace sceam {
namespace {

class GridSearchTest : public ::testing::Test {
 protected:
  // A 4 m x 3 m map at 5 cm with seeded random wall blocks (0.15–0.45 m squares), planned
  // at 0.1 m with the default 0.25 m robot radius.
  static PlanningGrid RandomMap(std::uint64_t seed) {
    PlanningGrid map = MakePlanningGrid(80, 60, 0.05, {0.0, 0.0}, kFreeCell);
    std::mt19937_64 random(seed);
    for (int block = 0; block < 12; ++block) {
      const int size = 3 + static_cast<int>(random() % 7);
      const int x0 = static_cast<int>(random() % 80), y0 = static_cast<int>(random() % 60);
      for (int y = y0; y < std::min(60, y0 + size); ++y) {
        for (int x = x0; x < std::min(80, x0 + size); ++x)
          map.values[map.Index({x, y})] = kOccupiedCell;
      }
    }
    return map;
  }

  // Both straight cells beside the step open, or both closed without being occupied
  // (inflation or unknown), as GridSearch allows.
  static bool DiagonalAllowed(const TraversabilityGrid& grid, const GridCoord& a,
                              const GridCoord& b) {
    const GridCoord beside[2] = {{b.x, a.y}, {a.x, b.y}};
    const bool open[2] = {grid.IsTraversable(beside[0]), grid.IsTraversable(beside[1])};
    return (open[0] && open[1]) ||
           (!open[0] && !open[1] && !grid.IsOccupied(beside[0]) && !grid.IsOccupied(beside[1]));
  }

  // Bellman–Ford by repeated relaxation over every cell: slow and obviously right. The
  // diagonal is the search's 99/70 cell.
  static std::vector<double> Oracle(const TraversabilityGrid& grid, int source) {
    std::vector<double> distance(grid.padded_size(), std::numeric_limits<double>::infinity());
    distance[source] = 0.0;
    for (bool changed = true; changed;) {
      changed = false;
      for (int y = 0; y < grid.height(); ++y) {
        for (int x = 0; x < grid.width(); ++x) {
          const int cell = grid.Index({x, y});
          if (!std::isfinite(distance[cell])) continue;
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const GridCoord next{x + dx, y + dy};
              if ((dx == 0 && dy == 0) || !grid.IsTraversable(next)) continue;
              if (dx != 0 && dy != 0 && !DiagonalAllowed(grid, {x, y}, next)) continue;
              const double step = grid.resolution() * (dx != 0 && dy != 0 ? 99.0 / 70.0 : 1.0);
              if (distance[cell] + step < distance[grid.Index(next)] - 1e-12) {
                distance[grid.Index(next)] = distance[cell] + step;
                changed = true;
              }
            }
          }
        }
      }
    }
    return distance;
  }

  static std::vector<int> TraversableCells(const TraversabilityGrid& grid) {
    std::vector<int> cells;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.IsTraversable(GridCoord{x, y})) cells.push_back(grid.Index({x, y}));
      }
    }
    return cells;
  }
};

TEST_F(GridSearchTest, DijkstraMatchesBellmanFord) {
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const TraversabilityGrid grid(RandomMap(seed), PathPlanningOptions{});
    const std::vector<int> cells = TraversableCells(grid);
    ASSERT_FALSE(cells.empty());
    GridSearch search(grid);
    search.Dijkstra(cells.front());
    const std::vector<double> oracle = Oracle(grid, cells.front());
    for (int cell : cells) {
      if (std::isfinite(oracle[cell])) {
        EXPECT_NEAR(search.Distance(cell), oracle[cell], 1e-9);
      } else {
        EXPECT_TRUE(std::isinf(search.Distance(cell)));
      }
    }
  }
}

TEST_F(GridSearchTest, AStarLengthMatchesDijkstraAndNeverCrossesAnInflatedObstacle) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const TraversabilityGrid grid(RandomMap(seed), PathPlanningOptions{});
    const std::vector<int> cells = TraversableCells(grid);
    GridSearch search(grid);
    std::mt19937_64 random(seed);
    for (int trial = 0; trial < 20; ++trial) {
      const int start = cells[random() % cells.size()];
      const int goal = cells[random() % cells.size()];
      search.Dijkstra(start, std::vector<int>{goal});
      const double reference = search.Distance(goal);
      const std::optional<GridPath> path = search.AStar(start, goal);
      ASSERT_EQ(path.has_value(), std::isfinite(reference));
      if (!path) continue;
      EXPECT_NEAR(path->length_m, reference, 1e-9);
      EXPECT_EQ(path->cells.front(), start);
      EXPECT_EQ(path->cells.back(), goal);
      // Every segment of the polyline, sampled every centimetre, stays on traversable cells.
      const std::vector<Point2> polyline = PathPolyline(grid, *path);
      for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const double length = (polyline[i + 1] - polyline[i]).norm();
        for (double s = 0.0; s <= length; s += 0.01) {
          const Point2 point = polyline[i] + (polyline[i + 1] - polyline[i]) * (s / length);
          ASSERT_TRUE(grid.IsTraversable(grid.CellAt(point))) << point.transpose();
        }
      }
      // Steps between consecutive cells are to neighbours and never cut an obstacle's corner.
      for (std::size_t i = 0; i + 1 < path->cells.size(); ++i) {
        const GridCoord a = grid.Coord(path->cells[i]), b = grid.Coord(path->cells[i + 1]);
        ASSERT_LE(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)), 1);
        if (a.x != b.x && a.y != b.y) {
          EXPECT_TRUE(DiagonalAllowed(grid, a, b));
        }
      }
    }
  }
}

// A corridor `width_m` wide along the diagonal of a 5 m square (or along x, through its
// middle), walls everywhere else; the distance from one end to the other.
double CorridorLength(double width_m, bool diagonal) {
  PlanningGrid map = MakePlanningGrid(100, 100, 0.05, {0.0, 0.0}, kOccupiedCell);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const Point2 c = map.CellCenter({x, y});
      const double off_axis =
          diagonal ? std::abs(c.x() - c.y()) / std::sqrt(2.0) : std::abs(c.y() - 2.5);
      if (off_axis < width_m / 2.0) map.values[map.Index({x, y})] = kFreeCell;
    }
  }
  const TraversabilityGrid grid(map, PathPlanningOptions{});
  const Point2 start = diagonal ? Point2(0.6, 0.6) : Point2(0.3, 2.5);
  const Point2 end = diagonal ? Point2(4.4, 4.4) : Point2(4.7, 2.5);
  const std::optional<int> from = grid.NearestTraversable(start, 0.3);
  const std::optional<int> to = grid.NearestTraversable(end, 0.3);
  if (!from || !to) return std::numeric_limits<double>::quiet_NaN();
  GridSearch search(grid);
  search.Dijkstra(*from, std::vector<int>{*to});
  return search.Distance(*to);
}

TEST(GridSearchCorridorTest, ACorridorAt45DegreesIsAsPassableAsAnAxisAlignedOne) {
  // 0.55 m leaves the 0.25 m inflation one planning cell at 45°, a staircase of cells
  // that touch only at corners.
  for (const double width_m : {0.55, 0.6, 0.7}) {
    EXPECT_TRUE(std::isfinite(CorridorLength(width_m, /*diagonal=*/false))) << width_m;
    EXPECT_TRUE(std::isfinite(CorridorLength(width_m, /*diagonal=*/true))) << width_m;
  }
}

TEST(GridSearchCorridorTest, AWallOfCellsTouchingAtCornersStillSeparates) {
  // Without inflation, so that the only thing between the halves is the wall's corners.
  PlanningGrid map = MakePlanningGrid(40, 40, 0.1, {0.0, 0.0}, kFreeCell);
  for (int i = 0; i < 40; ++i) map.values[map.Index({i, i})] = kOccupiedCell;
  PathPlanningOptions options;
  options.robot_radius_m = 0.0;
  const TraversabilityGrid grid(map, options);
  GridSearch search(grid);
  const int below = grid.Index(grid.CellAt({3.0, 1.0}));
  const int above = grid.Index(grid.CellAt({1.0, 3.0}));
  ASSERT_TRUE(grid.IsTraversable(below) && grid.IsTraversable(above));
  search.Dijkstra(below, std::vector<int>{above});
  EXPECT_TRUE(std::isinf(search.Distance(above)));
}

TEST_F(GridSearchTest, WallWithoutDoorSeparatesTheRooms) {
  PlanningGrid map = MakePlanningGrid(60, 40, 0.05, {0.0, 0.0}, kFreeCell);
  for (int y = 0; y < 40; ++y) map.values[map.Index({30, y})] = kOccupiedCell;
  const TraversabilityGrid grid(map, PathPlanningOptions{});
  GridSearch search(grid);
  const int left = grid.Index(grid.CellAt({0.5, 1.0}));
  const int right = grid.Index(grid.CellAt({2.5, 1.0}));
  EXPECT_FALSE(search.AStar(left, right).has_value());
  search.Dijkstra(left, std::vector<int>{right});
  EXPECT_TRUE(std::isinf(search.Distance(right)));
}

TEST_F(GridSearchTest, GeodesicsAreSymmetricAndMatchSingleSearches) {
  const TraversabilityGrid grid(RandomMap(1), PathPlanningOptions{});
  const std::vector<int> all = TraversableCells(grid);
  const std::vector<int> cells{all[0], all[all.size() / 3], all[all.size() / 2], all.back()};
  GridSearch search(grid);
  const Eigen::MatrixXd distances = GeodesicDistances(search, cells);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(distances(i, i), 0.0);
    search.Dijkstra(cells[i]);
    for (std::size_t j = 0; j < cells.size(); ++j) {
      EXPECT_EQ(distances(i, j), distances(j, i));
      if (i != j) {
        EXPECT_NEAR(distances(i, j), search.Distance(cells[j]), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace sceam
