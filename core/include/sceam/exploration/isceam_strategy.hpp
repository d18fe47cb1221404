#pragma once

#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/isceam_meshes.hpp"
#include "sceam/exploration/sceam_memory.hpp"
#include "sceam/exploration/sceam_strategy.hpp"
#include "sceam/exploration/strategy.hpp"

namespace sceam {

struct IsceamOptions {
  InformativeMeshOptions informative;
  double informative_weight = 1.0;
  double zeta = 0.3;                 // combined-mesh cells below this are not goals
  double peak_min_distance_m = 1.0;  // between peaks of the combined mesh
  // A combined peak this close to a visibility viewpoint is replaced by that viewpoint
  // (the better place to scan from); farther ones stay where they are.
  double fallback_radius_m = 1.5;
};

// iSCEAM (informative SCEAM): the peaks of the combined mesh, normalise(visibility +
// informative) thresholded at zeta, where the informative mesh is a GP over the
// occupancy grid's uncertain cells; each peak near a visibility viewpoint becomes that
// viewpoint, and with no uncertain cells (or no combined peak) the goals are the
// visibility viewpoints, as in SCEAM. The same trajectory memory decides what remains
// and when exploration is done. Stages: DetectViewpoints', "informative_mesh",
// "combined_peaks", "memory", then SequenceGoals'.
class IsceamStrategy : public ExplorationStrategy {
 public:
  IsceamStrategy(const ViewpointOptions& viewpoints, const SceamMemoryOptions& memory,
                 const IsceamOptions& isceam, const GoalPlanningOptions& goals,
                 const CompletionOptions& completion = {})
      : viewpoints_(viewpoints),
        memory_(memory),
        isceam_(isceam),
        goals_(goals),
        completion_(completion) {}

  Plan Decide(const MapView& view, const Pose2& robot, StrategyState& state,
              const StageCallback& on_stage_done = nullptr) const override;

 private:
  ViewpointOptions viewpoints_;
  SceamMemoryOptions memory_;
  IsceamOptions isceam_;
  GoalPlanningOptions goals_;
  CompletionOptions completion_;
};

}  // namespace sceam
