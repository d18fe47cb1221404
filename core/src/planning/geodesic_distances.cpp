#include "sceam/planning/geodesic_distances.hpp"

#include <limits>

namespace sceam {

Eigen::MatrixXd GeodesicDistances(GridSearch& search, std::span<const int> cells) {
  const auto n = static_cast<Eigen::Index>(cells.size());
  Eigen::MatrixXd distances =
      Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < n; ++i) {
    distances(i, i) = 0.0;
    if (i + 1 == n) break;
    search.Dijkstra(cells[i], cells.subspan(static_cast<std::size_t>(i) + 1));
    for (Eigen::Index j = i + 1; j < n; ++j) {
      distances(i, j) = distances(j, i) = search.Distance(cells[j]);
    }
  }
  return distances;
}

std::vector<Point2> PathPolyline(const TraversabilityGrid& grid, const GridPath& path) {
  std::vector<Point2> polyline;
  const std::size_t n = path.cells.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool turn = i == 0 || i + 1 == n ||
                      path.cells[i] - path.cells[i - 1] != path.cells[i + 1] - path.cells[i];
    if (turn) polyline.push_back(grid.CellCenter(path.cells[i]));
  }
  return polyline;
}

}  // namespace sceam
