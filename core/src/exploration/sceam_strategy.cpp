#include "sceam/exploration/sceam_strategy.hpp"

#include <cstdio>
#include <string>

#include "sceam/exploration/goal_sequencer.hpp"

namespace sceam {

void PlanRemainingViewpoints(std::span<const Point2> candidates, std::span<const double> scores,
                             const MapView& view, const Pose2& robot,
                             const SceamMemoryOptions& memory, const GoalPlanningOptions& goals,
                             StrategyState& state, Plan& plan, const StageCallback& on_stage_done) {
  plan.candidates.assign(candidates.begin(), candidates.end());
  const MemoryOutcome outcome = ApplySceamMemory(candidates, view.trajectory_nodes, memory, state);
  plan.search_radius_m = outcome.search_radius_m;
  std::vector<GoalCandidate> remaining;
  for (std::size_t i : outcome.remaining) {
    plan.remaining.push_back(candidates[i]);
    remaining.push_back({candidates[i], i < scores.size() ? scores[i] : 0.0, 0.0});
  }
  if (on_stage_done) on_stage_done("memory");
  if (outcome.exhausted) {
    plan.status = PlanStatus::kExplored;
    plan.done = true;
    char reason[128];
    std::snprintf(reason, sizeof reason,
                  "every viewpoint visited within %.2f m (the radius does not decay below %.2f m)",
                  outcome.search_radius_m, memory.min_search_radius_m);
    plan.reason = candidates.empty() ? "no viewpoints in the map" : reason;
    state.AssignIds(plan.goals, goals.id_match_radius_m);
    return;
  }
  SequenceGoals(remaining, GoalOrdering{}, view.grid, robot, goals, state, plan, on_stage_done);
}

Plan SceamStrategy::Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                           const StageCallback& on_stage_done) const {
  ViewpointResult viewpoints =
      DetectViewpoints(view.polygons, viewpoints_, std::nullopt, on_stage_done);
  Plan plan;
  PlanRemainingViewpoints(viewpoints.viewpoints, viewpoints.peak_values, view, robot, memory_,
                          goals_, state, plan, on_stage_done);
  plan.visibility_mesh = std::move(viewpoints.mesh);
  return plan;
}

}  // namespace sceam
