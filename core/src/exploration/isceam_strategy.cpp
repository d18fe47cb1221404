#include "sceam/exploration/isceam_strategy.hpp"

#include <algorithm>
#include <cmath>

#include "sceam/exploration/sceam_strategy.hpp"
#include "sceam/peaks/peak_local_max.hpp"

namespace sceam {
namespace {

struct Goals {
  std::vector<Point2> positions;
  std::vector<double> scores;
};

// Combined peaks, highest first, each moved onto a visibility viewpoint close enough.
Goals CombinedGoals(const Mesh& combined, const ViewpointResult& visibility,
                    const IsceamOptions& options) {
  const double cell = std::max(combined.grid.CellWidth(), combined.grid.CellHeight());
  const int min_distance =
      cell > 0.0 ? std::max(1, static_cast<int>(std::lround(options.peak_min_distance_m / cell)))
                 : 1;
  Goals goals;
  std::vector<bool> used(visibility.viewpoints.size(), false);
  for (const MeshCell& peak :
       PeakLocalMax(combined.mean, LocalMaximumOptions{.min_distance = min_distance})) {
    if (!combined.inside(peak.row, peak.col)) continue;
    Point2 position = combined.grid.CellCenter(peak.col, peak.row);
    std::size_t nearest = visibility.viewpoints.size();
    double nearest_distance = options.fallback_radius_m;
    for (std::size_t v = 0; v < visibility.viewpoints.size(); ++v) {
      const double distance = (visibility.viewpoints[v] - position).norm();
      if (distance <= nearest_distance) {
        nearest_distance = distance;
        nearest = v;
      }
    }
    if (nearest < visibility.viewpoints.size()) {
      if (used[nearest]) continue;
      used[nearest] = true;
      position = visibility.viewpoints[nearest];
    }
    goals.positions.push_back(position);
    goals.scores.push_back(combined.mean(peak.row, peak.col));
  }
  return goals;
}

}  // namespace

Plan IsceamStrategy::Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                            const StageCallback& on_stage_done) const {
  const ViewpointResult visibility =
      DetectViewpoints(view.polygons, viewpoints_, std::nullopt, on_stage_done);
  std::optional<Mesh> informative =
      visibility.viewpoints.empty()
          ? std::nullopt
          : InformativeMesh(view.grid, visibility.mesh, isceam_.informative);
  if (on_stage_done) on_stage_done("informative_mesh");
  Mesh combined = CombinedMesh(visibility.mesh, informative ? &*informative : nullptr,
                               isceam_.informative_weight, isceam_.zeta);
  Goals goals;
  if (informative) goals = CombinedGoals(combined, visibility, isceam_);
  if (goals.positions.empty()) {  // the method's fallback: the visibility viewpoints
    goals.positions = visibility.viewpoints;
    goals.scores = visibility.peak_values;
  }
  if (on_stage_done) on_stage_done("combined_peaks");

  Plan plan;
  PlanRemainingViewpoints(goals.positions, goals.scores, view, robot,
                          {memory_, goals_, completion_}, state, plan, on_stage_done);
  plan.visibility_mesh = visibility.mesh;
  plan.informative_mesh = std::move(informative);
  plan.combined_mesh = std::move(combined);
  return plan;
}

}  // namespace sceam
