#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/planning/grid_search.hpp"

namespace sceam {

// Shortest-path lengths in metres between every pair of the given cells (+inf where no
// path exists), symmetric with a zero diagonal. One Dijkstra per cell but the last, each
// stopping once the cells after it are settled: n - 1 searches that shrink as they go.
Eigen::MatrixXd GeodesicDistances(GridSearch& search, std::span<const int> cells);

// A path's cells as a polyline of cell centres (metres), keeping only the cells where
// the direction changes, so that each segment runs along the searched cells.
std::vector<Point2> PathPolyline(const TraversabilityGrid& grid, const GridPath& path);

}  // namespace sceam
