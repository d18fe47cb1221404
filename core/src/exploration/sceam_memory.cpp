#include "sceam/exploration/sceam_memory.hpp"

namespace sceam {

MemoryOutcome ApplySceamMemory(std::span<const Point2> candidates,
                               std::span<const Point2> trajectory_nodes,
                               const SceamMemoryOptions& options, StrategyState& state) {
  MemoryOutcome outcome;
  double radius = state.search_radius_m.value_or(options.search_radius_m);
  outcome.search_radius_m = radius;
  // Nothing to visit is not a reason to shrink the radius (the map may simply be small).
  if (candidates.empty()) {
    outcome.exhausted = true;
    return outcome;
  }
  for (;;) {
    outcome.remaining.clear();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (!AnyWithin(trajectory_nodes, candidates[i], radius) &&
          !AnyWithin(state.reached_goals, candidates[i], radius)) {
        outcome.remaining.push_back(i);
      }
    }
    if (!outcome.remaining.empty()) break;
    const double next = radius * options.radius_decay;
    if (next < options.min_search_radius_m || options.radius_decay >= 1.0) {
      outcome.exhausted = true;
      break;
    }
    radius = next;
  }
  state.search_radius_m = radius;
  outcome.search_radius_m = radius;
  return outcome;
}

}  // namespace sceam
