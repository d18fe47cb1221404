#pragma once

#include "sceam/exploration/frontier_strategy.hpp"
#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/sceam_memory.hpp"
#include "sceam/exploration/strategy.hpp"

namespace sceam {

// What SCEAM and iSCEAM do once their memory has no viewpoint left. The polygon map holds
// only what the scans saw: a room glimpsed through a door is a sliver too shallow for a
// viewpoint, so the method's rule (done when the memory is exhausted) stops with rooms
// unexplored: 19.6 % of a simulated house's area on average. With `frontiers` on, the
// next goal is then the reachable frontier of the occupancy grid that costs least, and
// the session is done only when none is left; once the robot stands in the new room the
// polygon map has its viewpoint again.
struct CompletionOptions {
  bool frontiers = true;
  FrontierStrategyOptions frontier = NearestMiddleFrontier();
  // While viewpoints are left, the frontiers this near the robot or a goal it reached, and
  // farther than this from every viewpoint left, join the viewpoints' tour: otherwise the
  // robot drives back to those corners at the end. 0: off.
  double left_behind_radius_m = 0.0;

  static FrontierStrategyOptions NearestMiddleFrontier() {
    FrontierStrategyOptions options = FrontierStrategyOptions::NearestFrontier();
    // The middle of a doorway's frontier, not its end beside the jamb, which the
    // inflated planning grid often cannot reach.
    options.goal_cell = FrontierGoalCell::kMiddle;
    return options;
  }
};

// SCEAM (spatial cognitive exploration and mapping): the viewpoints of the polygon map's
// visibility mesh (the GP of depth, DetectViewpoints) that the trajectory memory keeps
// (ApplySceamMemory), visited in the order of the shortest open path from the robot.
// Done when the memory is exhausted and (CompletionOptions) no frontier is left. Stages:
// DetectViewpoints', then "memory", then SequenceGoals'.
class SceamStrategy : public ExplorationStrategy {
 public:
  SceamStrategy(const ViewpointOptions& viewpoints, const SceamMemoryOptions& memory,
                const GoalPlanningOptions& goals, const CompletionOptions& completion = {})
      : viewpoints_(viewpoints), memory_(memory), goals_(goals), completion_(completion) {}

  Plan Decide(const MapView& view, const Pose2& robot, StrategyState& state,
              const StageCallback& on_stage_done = nullptr) const override;

 private:
  ViewpointOptions viewpoints_;
  SceamMemoryOptions memory_;
  GoalPlanningOptions goals_;
  CompletionOptions completion_;
};

// The part SCEAM and iSCEAM share: memory over `candidates` (with their scores), then
// goal sequencing; when no candidate is left (or none is reachable), the completion.
struct ViewpointPlanning {
  const SceamMemoryOptions& memory;
  const GoalPlanningOptions& goals;
  const CompletionOptions& completion;
};
void PlanRemainingViewpoints(std::span<const Point2> candidates, std::span<const double> scores,
                             const MapView& view, const Pose2& robot,
                             const ViewpointPlanning& options, StrategyState& state, Plan& plan,
                             const StageCallback& on_stage_done);

}  // namespace sceam
