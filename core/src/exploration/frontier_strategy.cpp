#include "sceam/exploration/frontier_strategy.hpp"

#include <string>

#include "sceam/exploration/goal_sequencer.hpp"
#include "sceam/frontier/wavefront_frontier_detector.hpp"

namespace sceam {

FrontierStrategyOptions FrontierStrategyOptions::Hybrid(double alpha) {
  FrontierStrategyOptions options;
  options.potential_scale = alpha;
  options.gain_scale = 1.0 - alpha;
  return options;
}

Plan FrontierStrategy::Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                              const StageCallback& on_stage_done) const {
  Plan plan;
  WavefrontFrontierDetector detector(frontier_.detection);
  const std::vector<Frontier> frontiers = detector.Detect(view.grid, robot.Translation());
  std::vector<GoalCandidate> candidates;
  std::size_t stood_at = 0;
  for (const Frontier& frontier : frontiers) {
    const GridCoord cell =
        frontier_.goal_cell == FrontierGoalCell::kClosest ? frontier.closest : frontier.middle;
    const Point2 position = view.grid.CellCenter(cell);
    // The robot stood there and the frontier stayed (unknown cells no beam can reach from
    // there, a ray shadow): going back cannot clear it either.
    if (state.WasReachedNear(position, goals_.blacklist_radius_m)) {
      plan.dropped.push_back({position, GoalDropReason::kBlacklisted});
      ++stood_at;
      continue;
    }
    GoalCandidate candidate{position, 0.0, frontier.size_m};
    const Point2 closest = view.grid.CellCenter(frontier.closest);
    if (cell != frontier.closest && !state.WasReachedNear(closest, goals_.blacklist_radius_m)) {
      candidate.fallback = closest;
    }
    candidates.push_back(candidate);
    plan.candidates.push_back(position);
  }
  plan.remaining = plan.candidates;
  if (on_stage_done) on_stage_done("frontiers");
  if (candidates.empty()) {
    plan.status = PlanStatus::kExplored;
    plan.done = true;
    plan.reason = "no frontier reachable from the robot is left";
    if (stood_at > 0) {
      plan.reason += " (" + std::to_string(stood_at) + " more where the robot stood already)";
    }
    state.AssignIds(plan.goals, goals_.id_match_radius_m);
    return plan;
  }
  const GoalOrdering ordering{.kind = GoalOrdering::Kind::kLowestCost,
                              .distance_weight = frontier_.potential_scale,
                              .gain_weight = frontier_.gain_scale};
  SequenceGoals(candidates, ordering, view.grid, robot, goals_, state, plan, on_stage_done);
  return plan;
}

}  // namespace sceam
