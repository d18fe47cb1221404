#pragma once

#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/goal_sequencer.hpp"
#include "sceam/exploration/strategy.hpp"
#include "sceam/frontier/frontier.hpp"

namespace sceam {

enum class FrontierGoalCell {
  kClosest,  // the frontier's cell nearest the robot (explore_lite's `initial`)
  kMiddle,   // the frontier's cell nearest its centroid
};

// explore_lite's defaults: the size term dominates (potential 1e-3, gain 1).
struct FrontierStrategyOptions {
  FrontierDetectionOptions detection;
  double potential_scale = 1e-3;  // per metre of path
  double gain_scale = 1.0;        // per metre of frontier
  FrontierGoalCell goal_cell = FrontierGoalCell::kClosest;
  // A frontier goal that went (seen or closed) where the robot can still drive (see
  // RecordGoneFrontiers) keeps frontiers this near it out of every later plan. 0: off.
  double reopened_radius_m = 1.0;

  // The method's baselines: cost = alpha · path length − (1 − alpha) · frontier size.
  static FrontierStrategyOptions Hybrid(double alpha);
  static FrontierStrategyOptions NearestFrontier() { return Hybrid(1.0); }
  static FrontierStrategyOptions InformationGreedy() { return Hybrid(0.0); }
};

struct FrontierGoals {
  std::vector<GoalCandidate> candidates;
  std::size_t stood_at = 0;  // left out: the robot stood there and the frontier stayed
  std::size_t reopened = 0;  // left out: a frontier goal went there before
};
// The frontiers of the robot's open space as goal candidates (at the cell `goal_cell`
// says, falling back to the one nearest the robot), after recording which of the last
// plan's frontier goals went (RecordGoneFrontiers). The ones left out go to `dropped`.
FrontierGoals FindFrontierGoals(const FrontierStrategyOptions& options,
                                const GoalPlanningOptions& goals, const MapView& view,
                                const Pose2& robot, StrategyState& state,
                                std::vector<DroppedGoal>& dropped);
// Keeps the plan's frontier goals for the next plan's RecordGoneFrontiers.
void RememberFrontierGoals(const Plan& plan, StrategyState& state);

// Frontier exploration as explore_lite scores it (Hörner 2016, after Yamauchi 1997):
// wavefront frontier detection from the robot, each frontier's goal cell scored by
// potential_scale · path length − gain_scale · size (both in metres; the path length is
// the planning grid's, not explore_lite's straight line), best first. Done when no
// reachable frontier is left. Stages: "frontiers", then SequenceGoals'.
class FrontierStrategy : public ExplorationStrategy {
 public:
  FrontierStrategy(const FrontierStrategyOptions& frontier, const GoalPlanningOptions& goals)
      : frontier_(frontier), goals_(goals) {}

  Plan Decide(const MapView& view, const Pose2& robot, StrategyState& state,
              const StageCallback& on_stage_done = nullptr) const override;

 private:
  FrontierStrategyOptions frontier_;
  GoalPlanningOptions goals_;
};

}  // namespace sceam
