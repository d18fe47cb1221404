#pragma once

#include "sceam/exploration/map_view.hpp"
#include "sceam/exploration/plan.hpp"
#include "sceam/exploration/strategy_state.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/geometry/pose2.hpp"

namespace sceam {

// The one contract of every exploration strategy: from the maps and the robot's pose, the
// goals still worth visiting, their order and the path to the first. A strategy holds
// only its options; what it remembers lives in the caller's StrategyState, so one
// strategy object can serve many sessions. Same maps, pose, state and options (seeds
// included): same plan. `on_stage_done` is called after each stage so that a caller
// with a clock can time them.
class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;

  virtual Plan Decide(const MapView& view, const Pose2& robot, StrategyState& state,
                      const StageCallback& on_stage_done = nullptr) const = 0;
};

}  // namespace sceam
