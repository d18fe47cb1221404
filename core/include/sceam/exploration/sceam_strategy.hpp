#pragma once

#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/sceam_memory.hpp"
#include "sceam/exploration/strategy.hpp"

namespace sceam {

// SCEAM (spatial cognitive exploration and mapping): the viewpoints of the polygon map's
// visibility mesh (the GP of depth, DetectViewpoints) that the trajectory memory keeps
// (ApplySceamMemory), visited in the order of the shortest open path from the robot.
// Done when the memory is exhausted. Stages: DetectViewpoints', then "memory", then
// SequenceGoals'.
class SceamStrategy : public ExplorationStrategy {
 public:
  SceamStrategy(const ViewpointOptions& viewpoints, const SceamMemoryOptions& memory,
                const GoalPlanningOptions& goals)
      : viewpoints_(viewpoints), memory_(memory), goals_(goals) {}

  Plan Decide(const MapView& view, const Pose2& robot, StrategyState& state,
              const StageCallback& on_stage_done = nullptr) const override;

 private:
  ViewpointOptions viewpoints_;
  SceamMemoryOptions memory_;
  GoalPlanningOptions goals_;
};

// The part SCEAM and iSCEAM share: memory over `candidates` (with their scores), then
// goal sequencing, or done.
void PlanRemainingViewpoints(std::span<const Point2> candidates, std::span<const double> scores,
                             const MapView& view, const Pose2& robot,
                             const SceamMemoryOptions& memory, const GoalPlanningOptions& goals,
                             StrategyState& state, Plan& plan, const StageCallback& on_stage_done);

}  // namespace sceam
