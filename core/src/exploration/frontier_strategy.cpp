#include "sceam/exploration/frontier_strategy.hpp"

#include <algorithm>
#include <string>

#include "sceam/exploration/goal_sequencer.hpp"
#include "sceam/frontier/wavefront_frontier_detector.hpp"

namespace sceam {
namespace {

// Whether the robot's open space still reaches the cell or one beside it: a cell that
// turned occupied shuts only itself.
bool ReachedBeside(const std::vector<std::uint8_t>& reached, const PlanningGrid& grid,
                   const GridCoord& cell) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const GridCoord next{cell.x + dx, cell.y + dy};
      if (grid.Contains(next) && reached[grid.Index(next)]) return true;
    }
  }
  return false;
}

// A frontier goal of the last plan with no frontier cell within radius_m now was seen
// through or closed. Since a cell once seen is never unknown again, a frontier comes back
// there only where a cell beside the unknown that was not open turns open again: a
// wall's face that grazing beams wore open and a head-on beam shut
// (OccupancyGridOptions::hit_log_odds against miss_log_odds), which opens again as the
// robot drives off, and going back shuts it again, for ever. (Clutter in a SLAM image
// can do the same with unknown space behind it: lab_b loses area to this rule.) Whether
// the goal's own cell has unknown beside it does not tell a face from a view: the face a
// metre along has. A goal the robot's open space no longer reaches is not recorded: cut
// off, it was neither seen nor closed.
void RecordGoneFrontiers(const std::vector<Frontier>& frontiers,
                         const std::vector<std::uint8_t>& reached, const PlanningGrid& grid,
                         double radius_m, StrategyState& state) {
  if (radius_m <= 0.0) return;
  for (const Point2& goal : state.frontier_goals) {
    const bool still_open = std::any_of(frontiers.begin(), frontiers.end(), [&](const Frontier& f) {
      return std::any_of(f.cells.begin(), f.cells.end(), [&](const GridCoord& cell) {
        return (grid.CellCenter(cell) - goal).squaredNorm() <= radius_m * radius_m;
      });
    });
    if (!still_open && ReachedBeside(reached, grid, grid.CellAt(goal)) &&
        !state.ClosedNear(goal, 0.5 * radius_m)) {
      state.closed_frontiers.push_back(goal);
    }
  }
}

}  // namespace

FrontierStrategyOptions FrontierStrategyOptions::Hybrid(double alpha) {
  FrontierStrategyOptions options;
  options.potential_scale = alpha;
  options.gain_scale = 1.0 - alpha;
  return options;
}

FrontierGoals FindFrontierGoals(const FrontierStrategyOptions& options,
                                const GoalPlanningOptions& goals, const MapView& view,
                                const Pose2& robot, StrategyState& state,
                                std::vector<DroppedGoal>& dropped) {
  FrontierGoals found;
  WavefrontFrontierDetector detector(options.detection);
  const std::vector<Frontier> frontiers = detector.Detect(view.grid, robot.Translation());
  RecordGoneFrontiers(frontiers, detector.reached(), view.grid, options.reopened_radius_m, state);
  for (const Frontier& frontier : frontiers) {
    const GridCoord cell =
        options.goal_cell == FrontierGoalCell::kClosest ? frontier.closest : frontier.middle;
    const Point2 position = view.grid.CellCenter(cell);
    // The robot stood there and the frontier stayed (unknown cells no beam can reach from
    // there, a ray shadow): going back cannot clear it either.
    if (state.WasReachedNear(position, goals.blacklist_radius_m)) {
      dropped.push_back({position, GoalDropReason::kBlacklisted});
      ++found.stood_at;
      continue;
    }
    if (state.ClosedNear(position, options.reopened_radius_m)) {
      dropped.push_back({position, GoalDropReason::kBlacklisted});
      ++found.reopened;
      continue;
    }
    GoalCandidate candidate{position, 0.0, frontier.size_m};
    const Point2 closest = view.grid.CellCenter(frontier.closest);
    if (cell != frontier.closest && !state.WasReachedNear(closest, goals.blacklist_radius_m)) {
      candidate.fallback = closest;
    }
    found.candidates.push_back(candidate);
  }
  return found;
}

void RememberFrontierGoals(const Plan& plan, StrategyState& state) {
  state.frontier_goals.clear();
  for (const PlannedGoal& goal : plan.goals) {
    if (goal.kind == GoalKind::kFrontier) state.frontier_goals.push_back(goal.position);
  }
}

Plan FrontierStrategy::Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                              const StageCallback& on_stage_done) const {
  Plan plan;
  const FrontierGoals found =
      FindFrontierGoals(frontier_, goals_, view, robot, state, plan.dropped);
  for (const GoalCandidate& candidate : found.candidates) {
    plan.candidates.push_back(candidate.position);
  }
  plan.remaining = plan.candidates;
  if (on_stage_done) on_stage_done("frontiers");
  if (found.candidates.empty()) {
    plan.status = PlanStatus::kExplored;
    plan.done = true;
    plan.reason = "no frontier reachable from the robot is left";
    if (found.stood_at > 0) {
      plan.reason += " (" + std::to_string(found.stood_at) + " more where the robot stood already)";
    }
    if (found.reopened > 0) {
      plan.reason += " (" + std::to_string(found.reopened) + " more that closed and opened again)";
    }
    state.frontier_goals.clear();
    state.AssignIds(plan.goals, goals_.id_match_radius_m);
    return plan;
  }
  const GoalOrdering ordering{.kind = GoalOrdering::Kind::kLowestCost,
                              .distance_weight = frontier_.potential_scale,
                              .gain_weight = frontier_.gain_scale};
  SequenceGoals(found.candidates, ordering, view.grid, robot, goals_, state, plan, on_stage_done);
  RememberFrontierGoals(plan, state);
  return plan;
}

}  // namespace sceam
