#include "sceam/exploration/goal_sequencer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/planning/geodesic_distances.hpp"
#include "sceam/planning/grid_search.hpp"
#include "sceam/planning/traversability_grid.hpp"

namespace sceam {
namespace {

void Notify(const StageCallback& on_stage_done, std::string_view stage) {
  if (on_stage_done) on_stage_done(stage);
}

struct Resolved {
  PlannedGoal goal;
  int cell = 0;
  double gain = 0.0;
  std::optional<int> fallback_cell;
};

// Region, blacklist, snapping, duplicates and reachability, in that order; the kept goals
// carry their path length from the robot.
std::vector<Resolved> Resolve(std::span<const GoalCandidate> candidates,
                              const TraversabilityGrid& grid, GridSearch& search, int robot_cell,
                              const GoalPlanningOptions& options, const StrategyState& state,
                              std::vector<DroppedGoal>& dropped) {
  std::optional<PolygonContainment> region;
  if (options.region) region.emplace(*options.region);
  std::vector<Resolved> snapped;
  std::unordered_map<int, std::size_t> by_cell;
  for (const GoalCandidate& candidate : candidates) {
    auto drop = [&](GoalDropReason reason) { dropped.push_back({candidate.position, reason}); };
    if (region && !region->Contains(candidate.position)) {
      drop(GoalDropReason::kOutsideRegion);
      continue;
    }
    if (state.IsBlacklisted(candidate.position, options.blacklist_radius_m)) {
      drop(GoalDropReason::kBlacklisted);
      continue;
    }
    const double snap_m = options.paths.goal_snap_radius_m;
    // A fallback the robot failed to reach is no way out either: its goal would be
    // proposed, failed and proposed again without end.
    const bool fallback_usable =
        candidate.fallback && !state.IsBlacklisted(*candidate.fallback, options.blacklist_radius_m);
    const std::optional<int> fallback_cell =
        fallback_usable ? grid.NearestTraversable(*candidate.fallback, snap_m) : std::nullopt;
    std::optional<int> cell = grid.NearestTraversable(candidate.position, snap_m);
    if (!cell && fallback_cell) cell = fallback_cell;
    if (!cell) {
      drop(GoalDropReason::kNoTraversableCell);
      continue;
    }
    Resolved resolved{PlannedGoal{.position = grid.CellCenter(*cell),
                                  .requested = candidate.position,
                                  .score = candidate.score,
                                  .arrival_radius_m = candidate.arrival_radius_m,
                                  .kind = candidate.kind},
                      *cell, candidate.gain, fallback_cell != cell ? fallback_cell : std::nullopt};
    const auto [it, inserted] = by_cell.try_emplace(*cell, snapped.size());
    if (inserted) {
      snapped.push_back(resolved);
    } else if (candidate.score > snapped[it->second].goal.score) {
      dropped.push_back({snapped[it->second].goal.requested, GoalDropReason::kDuplicate});
      snapped[it->second] = resolved;
    } else {
      drop(GoalDropReason::kDuplicate);
    }
  }
  std::vector<int> cells;
  for (const Resolved& resolved : snapped) {
    cells.push_back(resolved.cell);
    if (resolved.fallback_cell) cells.push_back(*resolved.fallback_cell);
  }
  if (!cells.empty()) search.Dijkstra(robot_cell, cells);
  std::vector<Resolved> reachable;
  for (Resolved& resolved : snapped) {
    resolved.goal.distance_m = search.Distance(resolved.cell);
    if (!std::isfinite(resolved.goal.distance_m) && resolved.fallback_cell) {
      resolved.cell = *resolved.fallback_cell;
      resolved.goal.position = grid.CellCenter(resolved.cell);
      resolved.goal.distance_m = search.Distance(resolved.cell);
    }
    if (std::isfinite(resolved.goal.distance_m)) {
      reachable.push_back(resolved);
    } else {
      dropped.push_back({resolved.goal.requested, GoalDropReason::kUnreachable});
    }
  }
  return reachable;
}

void OrderByOpenPath(std::vector<Resolved>& goals, GridSearch& search,
                     const GoalOrderOptions& options, Plan& plan,
                     const StageCallback& on_stage_done) {
  std::vector<int> cells;
  for (const Resolved& goal : goals) cells.push_back(goal.cell);
  // Node 0 is the robot, whose row the reachability search already found.
  const Eigen::MatrixXd between = GeodesicDistances(search, cells);
  const auto n = static_cast<Eigen::Index>(goals.size());
  Eigen::MatrixXd distances(n + 1, n + 1);
  distances(0, 0) = 0.0;
  distances.bottomRightCorner(n, n) = between;
  for (Eigen::Index i = 0; i < n; ++i) {
    distances(0, i + 1) = distances(i + 1, 0) = goals[static_cast<std::size_t>(i)].goal.distance_m;
  }
  Notify(on_stage_done, "geodesics");
  const OrderResult order = SolveOpenPath(distances, options);
  std::vector<Resolved> ordered;
  for (int node : order.path.order) ordered.push_back(goals[static_cast<std::size_t>(node - 1)]);
  goals = std::move(ordered);
  plan.order_method = order.method;
  plan.order_proven_optimal = order.proven_optimal;
  plan.order_iterations = order.iterations;
  plan.order_length_m = order.path.length;
}

void OrderByCost(std::vector<Resolved>& goals, const GoalOrdering& ordering) {
  for (Resolved& goal : goals) {
    goal.goal.score =
        -(ordering.distance_weight * goal.goal.distance_m - ordering.gain_weight * goal.gain);
  }
  std::stable_sort(goals.begin(), goals.end(), [](const Resolved& a, const Resolved& b) {
    return a.goal.score > b.goal.score;
  });
}

// The goals reachable on the map inflated as `paths` says, with the grid and search that
// found them: the order and the path are searched on them too.
struct Reach {
  std::unique_ptr<TraversabilityGrid> grid;
  std::unique_ptr<GridSearch> search;
  std::optional<int> robot_cell;  // none: the robot stands in an obstacle's inflation
  std::vector<Resolved> goals;
  std::vector<DroppedGoal> dropped;
};

Reach GridFor(const PlanningGrid& map, const PathPlanningOptions& paths, const Pose2& robot) {
  Reach reach;
  reach.grid = std::make_unique<TraversabilityGrid>(map, paths);
  reach.search = std::make_unique<GridSearch>(*reach.grid);
  reach.robot_cell = reach.grid->NearestTraversable(robot.Translation(), paths.goal_snap_radius_m);
  return reach;
}

void ResolveOn(Reach& reach, std::span<const GoalCandidate> candidates,
               const GoalPlanningOptions& options, const StrategyState& state) {
  if (!reach.robot_cell) return;
  reach.goals = Resolve(candidates, *reach.grid, *reach.search, *reach.robot_cell, options, state,
                        reach.dropped);
}

}  // namespace

void SequenceGoals(std::span<const GoalCandidate> candidates, const GoalOrdering& ordering,
                   const PlanningGrid& grid, const Pose2& robot, const GoalPlanningOptions& options,
                   StrategyState& state, Plan& plan, const StageCallback& on_stage_done) {
  Reach reach = GridFor(grid, options.paths, robot);
  Notify(on_stage_done, "planning_grid");
  ResolveOn(reach, candidates, options, state);
  std::vector<Resolved> squeezed_only;
  // Only what a smaller clearance can change is retried (no path, or no free cell outside
  // the inflation; everything when the robot itself stands in it); the other drops stand.
  std::vector<GoalCandidate> retried;
  if (options.paths.CanSqueeze()) {
    if (!reach.robot_cell) {
      retried.assign(candidates.begin(), candidates.end());
    } else {
      auto squeezable = [](const DroppedGoal& dropped) {
        return dropped.reason == GoalDropReason::kUnreachable ||
               dropped.reason == GoalDropReason::kNoTraversableCell;
      };
      std::vector<Point2> positions;
      for (const DroppedGoal& dropped : reach.dropped) {
        if (squeezable(dropped)) positions.push_back(dropped.position);
      }
      std::erase_if(reach.dropped, squeezable);
      std::copy_if(candidates.begin(), candidates.end(), std::back_inserter(retried),
                   [&](const GoalCandidate& candidate) {
                     return std::find(positions.begin(), positions.end(), candidate.position) !=
                            positions.end();
                   });
    }
  }
  if (!retried.empty()) {
    Reach squeezed = GridFor(grid, options.paths.Squeezed(), robot);
    ResolveOn(squeezed, retried, options, state);
    for (Resolved& resolved : squeezed.goals) {
      resolved.goal.clearance_m = options.paths.squeeze_radius_m;
    }
    reach.dropped.insert(reach.dropped.end(), squeezed.dropped.begin(), squeezed.dropped.end());
    if (reach.goals.empty() && !squeezed.goals.empty()) {
      // Nothing is reachable with the margin: the squeezed grid orders the goals and plans
      // the path.
      squeezed.dropped = std::move(reach.dropped);
      reach = std::move(squeezed);
    } else {
      // Kept behind the goals reachable with the margin, so that the set of goals does not
      // change with where the robot stands (a goal missing from a plan counts as seen to).
      squeezed_only = std::move(squeezed.goals);
    }
  }
  Notify(on_stage_done, "reachability");
  plan.dropped.insert(plan.dropped.end(), reach.dropped.begin(), reach.dropped.end());
  if (!reach.robot_cell) {
    plan.status = PlanStatus::kRobotBlocked;
    plan.done = false;
    plan.reason = "the robot is not on traversable space of the planning grid";
    return;
  }
  std::vector<Resolved>& goals = reach.goals;
  if (goals.empty()) {
    plan.status = PlanStatus::kNoReachableGoal;
    plan.done = true;
    plan.reason = std::to_string(candidates.size()) + " goal(s) left, none reachable";
    state.AssignIds(plan.goals, options.id_match_radius_m);
    return;
  }
  if (ordering.kind == GoalOrdering::Kind::kShortestOpenPath) {
    OrderByOpenPath(goals, *reach.search, options.order, plan, on_stage_done);
  } else {
    OrderByCost(goals, ordering);
  }
  Notify(on_stage_done, "order");

  for (const Resolved& goal : goals) plan.goals.push_back(goal.goal);
  std::stable_sort(
      squeezed_only.begin(), squeezed_only.end(),
      [](const Resolved& a, const Resolved& b) { return a.goal.distance_m < b.goal.distance_m; });
  for (const Resolved& goal : squeezed_only) plan.goals.push_back(goal.goal);
  plan.clearance_m = plan.goals.front().clearance_m;
  if (const std::optional<GridPath> path =
          reach.search->AStar(*reach.robot_cell, goals.front().cell)) {
    plan.path = PathPolyline(*reach.grid, *path);
    plan.path_length_m = path->length_m;
  }
  Notify(on_stage_done, "path");
  state.AssignIds(plan.goals, options.id_match_radius_m);
  plan.status = PlanStatus::kGoalsAhead;
  plan.done = false;
  plan.reason = std::to_string(plan.goals.size()) + " goal(s) ahead";
  char clearance[96] = "";
  if (plan.clearance_m) {
    std::snprintf(clearance, sizeof clearance, " (with %g m clearance, not %g m)",
                  *plan.clearance_m, options.paths.robot_radius_m);
  } else if (!squeezed_only.empty()) {
    std::snprintf(clearance, sizeof clearance, " (the last %zu only with %g m clearance)",
                  squeezed_only.size(), options.paths.squeeze_radius_m);
  }
  plan.reason += clearance;
}

}  // namespace sceam
