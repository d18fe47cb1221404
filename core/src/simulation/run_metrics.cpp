#include "sceam/simulation/run_metrics.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "sceam/mapping/trajectory.hpp"

namespace sceam {
namespace {

double NearestDistance(const Point2& point, const std::vector<Point2>& points) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Point2& other : points) nearest = std::min(nearest, (other - point).norm());
  return nearest;
}

void CountGoals(const World& world, const RunRecord& record,
                const std::vector<Point2>& truth_viewpoints, RunMetrics& metrics) {
  // The start counts as a goal: the robot stood and scanned there.
  std::set<int> visited;
  if (const std::optional<int> room = world.rooms().RoomAt(record.start.Translation())) {
    visited.insert(*room);
  }
  double error_sum = 0.0;
  int error_count = 0;
  double viewpoint_error_sum = 0.0;
  int viewpoint_error_count = 0;
  for (const GoalRecord& goal : record.goals) {
    switch (goal.outcome) {
      case GoalOutcome::kReached:
        ++metrics.goals_reached;
        if (const std::optional<int> room = world.rooms().RoomAt(goal.true_pose.Translation())) {
          visited.insert(*room);
        }
        break;
      case GoalOutcome::kFailed:
        ++metrics.goals_failed;
        break;
      case GoalOutcome::kUnreachable:
        ++metrics.goals_unreachable;
        continue;  // never a goal the robot set out for
      case GoalOutcome::kSuperseded:
        ++metrics.goals_superseded;
        continue;  // a prediction the robot never stood at: a better one replaced it
    }
    if (!truth_viewpoints.empty()) {
      const double error = NearestDistance(goal.position, truth_viewpoints);
      error_sum += error;
      ++error_count;
      if (goal.kind == GoalKind::kViewpoint) {
        viewpoint_error_sum += error;
        ++viewpoint_error_count;
      }
    }
  }
  metrics.rooms = world.rooms().size();
  metrics.rooms_visited = static_cast<int>(visited.size());
  for (int room = 0; room < metrics.rooms; ++room) {
    if (visited.count(room) == 0) {
      metrics.rooms_missed.push_back(
          {room, world.rooms().AreaM2(room), world.rooms().Bounds(room)});
    }
  }
  if (metrics.rooms > 0) {
    metrics.rooms_visited_fraction = static_cast<double>(metrics.rooms_visited) / metrics.rooms;
  }
  if (error_count > 0) metrics.viewpoint_error_mean_m = error_sum / error_count;
  if (viewpoint_error_count > 0) {
    metrics.viewpoint_goal_error_mean_m = viewpoint_error_sum / viewpoint_error_count;
  }
}

}  // namespace

RunMetrics ComputeRunMetrics(const World& world, const RunRecord& record,
                             const PlanningGrid& final_map,
                             const std::vector<Point2>& truth_viewpoints,
                             const RunMetricsOptions& options,
                             const std::vector<std::uint8_t>* explorable) {
  RunMetrics metrics;
  std::vector<std::uint8_t> computed;
  if (!explorable && final_map.resolution_m > 0.0) {
    computed = ExplorableCells(world, CoverageTruth(world.free_space(), final_map.resolution_m),
                               record.start.Translation(), options.explorable);
  }
  const MapCoverage coverage = ComputeMapCoverage(world.free_space(), final_map, options.coverage,
                                                  explorable ? *explorable : computed);
  metrics.area_explored = coverage.ExploredFraction();
  metrics.false_free_percent = coverage.FalseFreePercent();
  metrics.explored_area_m2 = coverage.explored_cells * coverage.cell_area_m2;
  metrics.true_free_area_m2 = coverage.true_free_cells * coverage.cell_area_m2;
  metrics.explorable_fraction = coverage.ExplorableFraction();
  metrics.explorable_area_m2 = coverage.explorable_cells * coverage.cell_area_m2;
  metrics.area_explored_of_explorable = coverage.ExploredOfExplorable();
  metrics.path_length_m = record.path_length_m;
  metrics.sim_time_s = record.sim_time_s;
  metrics.decisions = record.decisions;
  CountGoals(world, record, truth_viewpoints, metrics);

  std::vector<Point2> path;
  std::vector<Pose2> truth, estimate;
  for (const RunSample& sample : record.samples) {
    path.push_back(sample.true_pose.Translation());
    truth.push_back(sample.true_pose);
    estimate.push_back(sample.estimate);
  }
  metrics.path_repetition = PathRepetition(path, options.repetition);
  metrics.trajectory_rms_error_m = RmsPositionError(estimate, truth);
  if (!record.samples.empty()) {
    metrics.final_position_error_m = (record.samples.back().estimate.Translation() -
                                      record.samples.back().true_pose.Translation())
                                         .norm();
  }
  const std::optional<OracleTour> oracle = ComputeOracleTour(
      world.free_space(), record.start.Translation(), truth_viewpoints, options.oracle);
  if (oracle && !oracle->order.empty()) {
    metrics.oracle_tour_m = oracle->length_m;
    if (oracle->length_m > 0.0) metrics.oracle_ratio = metrics.path_length_m / oracle->length_m;
  }
  metrics.completed = record.stop == StopReason::kExplored;
  metrics.stop_reason = std::string(ToString(record.stop));
  metrics.stop_message = record.stop_message;
  return metrics;
}

}  // namespace sceam
