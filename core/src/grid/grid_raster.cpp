#include "sceam/grid/grid_raster.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sceam {
namespace {

// Visits the cells whose interior the segment a-b (in grid units) passes through:
// samples a quarter cell apart, skipping those on a cell's edge, so that a wall along a
// grid line marks neither neighbour (their centres already say which side is inside).
template <typename Visit>
void ForEachCellCrossed(const Point2& a, const Point2& b, Visit&& visit) {
  constexpr double kOnEdge = 1e-6;
  const int samples = static_cast<int>(std::ceil((b - a).norm() * 4.0)) + 1;
  for (int i = 0; i <= samples; ++i) {
    const Point2 point = a + (b - a) * (static_cast<double>(i) / samples);
    const double fx = point.x() - std::floor(point.x());
    const double fy = point.y() - std::floor(point.y());
    if (fx < kOnEdge || fx > 1.0 - kOnEdge || fy < kOnEdge || fy > 1.0 - kOnEdge) continue;
    visit(static_cast<int>(std::floor(point.x())), static_cast<int>(std::floor(point.y())));
  }
}

}  // namespace

std::vector<std::uint8_t> RasterizeInside(const MultiPolygon& polygons, const PlanningGrid& grid) {
  std::vector<std::uint8_t> inside(static_cast<std::size_t>(grid.width) * grid.height, 0);
  std::vector<double> crossings;
  for (int row = 0; row < grid.height; ++row) {
    const double y = grid.origin.y() + (row + 0.5) * grid.resolution_m;
    crossings.clear();
    ForEachEdge(polygons, [&](const Point2& a, const Point2& b) {
      if ((a.y() <= y) != (b.y() <= y)) {
        crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    });
    std::sort(crossings.begin(), crossings.end());
    // Cells whose centre lies in [crossings[2k], crossings[2k + 1]).
    auto first_col_from = [&](double x) {
      const double col = std::ceil((x - grid.origin.x()) / grid.resolution_m - 0.5);
      return static_cast<int>(std::clamp(col, 0.0, static_cast<double>(grid.width)));
    };
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const int begin = first_col_from(crossings[k]);
      const int end = first_col_from(crossings[k + 1]);
      std::fill_n(inside.begin() + static_cast<std::ptrdiff_t>(row) * grid.width + begin,
                  std::max(0, end - begin), std::uint8_t{1});
    }
  }
  return inside;
}

PlanningGrid RasterizeFloorPlan(const MultiPolygon& plan, double resolution_m, double margin_m) {
  assert(resolution_m > 0.0 && margin_m >= 0.0);
  const BoundingBox box = Bounds(plan);
  const Point2 origin(std::floor((box.min.x() - margin_m) / resolution_m) * resolution_m,
                      std::floor((box.min.y() - margin_m) / resolution_m) * resolution_m);
  const int width =
      static_cast<int>(std::ceil((box.max.x() + margin_m - origin.x()) / resolution_m));
  const int height =
      static_cast<int>(std::ceil((box.max.y() + margin_m - origin.y()) / resolution_m));
  PlanningGrid grid = MakePlanningGrid(width, height, resolution_m, origin, kOccupiedCell);
  const std::vector<std::uint8_t> inside = RasterizeInside(plan, grid);
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (inside[i]) grid.values[i] = kFreeCell;
  }
  ForEachEdge(plan, [&](const Point2& a, const Point2& b) {
    ForEachCellCrossed((a - origin) / resolution_m, (b - origin) / resolution_m, [&](int x, int y) {
      if (grid.Contains({x, y})) grid.values[grid.Index({x, y})] = kOccupiedCell;
    });
  });
  return grid;
}

void FillOutside(PlanningGrid& grid, const MultiPolygon& region, std::int8_t value) {
  const std::vector<std::uint8_t> inside = RasterizeInside(region, grid);
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (!inside[i]) grid.values[i] = value;
  }
}

}  // namespace sceam
