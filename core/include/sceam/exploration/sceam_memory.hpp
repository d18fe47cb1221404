#pragma once

#include <span>
#include <vector>

#include "sceam/exploration/strategy_state.hpp"
#include "sceam/geometry/polygon.hpp"

namespace sceam {

// SCEAM's memory, the method's code defaults (with trajectory nodes every 0.1 m, which
// TrajectoryOptions sets).
struct SceamMemoryOptions {
  double search_radius_m = 2.0;
  double radius_decay = 0.5;  // lambda
  double min_search_radius_m = 1.3;
  // A viewpoint goal counts as reached this close: half the radius the memory counts
  // as visited, so that the robot leaves it visited even after the radius has decayed
  // once (2.0 -> 1.0 m is below the 1.3 m minimum, so it never decays further).
  double arrival_radius_m = 1.0;
};

struct MemoryOutcome {
  std::vector<std::size_t> remaining;  // indices of the candidates still to visit
  double search_radius_m = 0.0;        // the radius that selected them
  bool exhausted = false;              // none left and the radius fell below its minimum
};

// The trajectory memory of SCEAM: a candidate is visited when a trajectory node (or a
// goal reported reached) lies within the search radius of it. When every candidate is
// visited the radius shrinks by the decay factor and the test is repeated, until a
// candidate remains or the radius would fall below its minimum: then exploration is done.
// The radius is kept in the state, so it only ever shrinks within a session; with no
// candidates at all it is left alone.
MemoryOutcome ApplySceamMemory(std::span<const Point2> candidates,
                               std::span<const Point2> trajectory_nodes,
                               const SceamMemoryOptions& options, StrategyState& state);

}  // namespace sceam
