#include "sceam/exploration/sceam_strategy.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "sceam/exploration/goal_sequencer.hpp"

namespace sceam {
namespace {

// Replaces a plan that ran out of viewpoints by the completion's frontier plan, keeping
// what the viewpoint stages found (candidates, memory, radius) for the caller to see.
void CompleteWithFrontiers(const MapView& view, const Pose2& robot,
                           const ViewpointPlanning& options, StrategyState& state, Plan& plan,
                           const StageCallback& on_stage_done) {
  const std::string viewpoint_reason = std::move(plan.reason);
  const PlanStatus viewpoint_status = plan.status;
  Plan frontier_plan = FrontierStrategy(options.completion.frontier, options.goals)
                           .Decide(view, robot, state, on_stage_done);
  frontier_plan.candidates = std::move(plan.candidates);
  frontier_plan.remaining = std::move(plan.remaining);
  frontier_plan.search_radius_m = plan.search_radius_m;
  for (DroppedGoal& dropped : plan.dropped) frontier_plan.dropped.push_back(dropped);
  frontier_plan.reason = viewpoint_reason + "; " + frontier_plan.reason;
  // Viewpoints left that cannot be reached are not "explored", frontier or not.
  if (frontier_plan.done && viewpoint_status == PlanStatus::kNoReachableGoal) {
    frontier_plan.status = PlanStatus::kNoReachableGoal;
  }
  plan = std::move(frontier_plan);
}

// Appends to `goals` the frontiers the viewpoints' tour would leave behind: those near
// the robot or near a goal it reached (corners of rooms it stood in) and far from every
// viewpoint left (whose view will not clear them). The completion would drive back to
// them once the viewpoints are done, from wherever the tour ended.
void AddLeftBehindFrontiers(const MapView& view, const Pose2& robot,
                            const ViewpointPlanning& options, StrategyState& state,
                            std::span<const Point2> viewpoints_left,
                            std::vector<GoalCandidate>& goals) {
  const double radius_m = options.completion.left_behind_radius_m;
  // Frontiers the robot stood at or saw go are dropped here as in any frontier plan; the
  // viewpoint plan does not list them.
  std::vector<DroppedGoal> not_listed;
  const FrontierGoals found =
      FindFrontierGoals(options.completion.frontier, options.goals, view, robot, state, not_listed);
  const Point2 at = robot.Translation();
  for (const GoalCandidate& candidate : found.candidates) {
    const bool behind = (candidate.position - at).squaredNorm() <= radius_m * radius_m ||
                        state.WasReachedNear(candidate.position, radius_m);
    if (behind && !AnyWithin(viewpoints_left, candidate.position, radius_m)) {
      goals.push_back(candidate);
    }
  }
}

}  // namespace

void PlanRemainingViewpoints(std::span<const Point2> candidates, std::span<const double> scores,
                             const MapView& view, const Pose2& robot,
                             const ViewpointPlanning& options, StrategyState& state, Plan& plan,
                             const StageCallback& on_stage_done) {
  plan.candidates.assign(candidates.begin(), candidates.end());
  const MemoryOutcome outcome =
      ApplySceamMemory(candidates, view.trajectory_nodes, options.memory, state);
  plan.search_radius_m = outcome.search_radius_m;
  std::vector<GoalCandidate> remaining;
  for (std::size_t i : outcome.remaining) {
    plan.remaining.push_back(candidates[i]);
    remaining.push_back({candidates[i], i < scores.size() ? scores[i] : 0.0, 0.0,
                         options.memory.arrival_radius_m, GoalKind::kViewpoint});
  }
  if (on_stage_done) on_stage_done("memory");
  if (outcome.exhausted) {
    plan.status = PlanStatus::kExplored;
    plan.done = true;
    char reason[128];
    std::snprintf(reason, sizeof reason,
                  "every viewpoint visited within %.2f m (the radius does not decay below %.2f m)",
                  outcome.search_radius_m, options.memory.min_search_radius_m);
    plan.reason = candidates.empty() ? "no viewpoints in the map" : reason;
  } else {
    const bool left_behind =
        options.completion.frontiers && options.completion.left_behind_radius_m > 0.0;
    if (left_behind) AddLeftBehindFrontiers(view, robot, options, state, plan.remaining, remaining);
    SequenceGoals(remaining, GoalOrdering{}, view.grid, robot, options.goals, state, plan,
                  on_stage_done);
    if (left_behind) RememberFrontierGoals(plan, state);
  }
  const bool out_of_viewpoints = plan.done && plan.status != PlanStatus::kRobotBlocked;
  if (out_of_viewpoints && options.completion.frontiers) {
    CompleteWithFrontiers(view, robot, options, state, plan, on_stage_done);
    return;
  }
  if (outcome.exhausted) state.AssignIds(plan.goals, options.goals.id_match_radius_m);
}

Plan SceamStrategy::Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                           const StageCallback& on_stage_done) const {
  ViewpointResult viewpoints =
      DetectViewpoints(view.polygons, viewpoints_, std::nullopt, on_stage_done);
  Plan plan;
  PlanRemainingViewpoints(viewpoints.viewpoints, viewpoints.peak_values, view, robot,
                          {memory_, goals_, completion_}, state, plan, on_stage_done);
  plan.visibility_mesh = std::move(viewpoints.mesh);
  return plan;
}

}  // namespace sceam
