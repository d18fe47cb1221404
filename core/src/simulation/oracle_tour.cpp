#include "sceam/simulation/oracle_tour.hpp"

#include <cmath>

#include "sceam/grid/grid_raster.hpp"
#include "sceam/planning/geodesic_distances.hpp"
#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam {

std::optional<OracleTour> ComputeOracleTour(const MultiPolygon& free_space, const Point2& start,
                                            const std::vector<Point2>& viewpoints,
                                            const OracleTourOptions& options) {
  const PlanningGrid plan = RasterizeFloorPlan(free_space, options.raster_resolution_m);
  const TraversabilityGrid grid(plan, options.paths);
  GridSearch search(grid);
  const double snap = options.paths.goal_snap_radius_m;
  const std::optional<int> start_cell = grid.NearestTraversable(start, snap);
  if (!start_cell) return std::nullopt;
  // Viewpoints snapped onto traversable cells, then kept when the start reaches them.
  search.Dijkstra(*start_cell);
  OracleTour tour;
  std::vector<int> cells{*start_cell};
  std::vector<Point2> kept;
  for (const Point2& viewpoint : viewpoints) {
    if ((viewpoint - start).norm() < options.visited_at_start_m) {
      ++tour.visited_at_start;
      continue;
    }
    const std::optional<int> cell = grid.NearestTraversable(viewpoint, snap);
    if (!cell || !std::isfinite(search.Distance(*cell))) {
      ++tour.unreachable;
      continue;
    }
    cells.push_back(*cell);
    kept.push_back(viewpoint);
  }
  if (kept.empty()) return tour;
  const Eigen::MatrixXd distances = GeodesicDistances(search, cells);
  const OrderResult order = SolveOpenPath(distances, options.order);
  tour.length_m = order.path.length;
  for (int node : order.path.order) tour.order.push_back(kept[node - 1]);
  return tour;
}

}  // namespace sceam
