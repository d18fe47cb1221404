#pragma once

#include <memory>
#include <string_view>

#include "sceam/common/result.hpp"
#include "sceam/exploration/frontier_strategy.hpp"
#include "sceam/exploration/goal_planning_options.hpp"
#include "sceam/exploration/isceam_strategy.hpp"
#include "sceam/exploration/sceam_memory.hpp"
#include "sceam/exploration/strategy.hpp"

namespace sceam {

enum class StrategyPreset {
  kSceam,
  kIsceam,
  kNearestFrontier,
  kInformationGreedy,
  kHybrid25,
  kHybrid50,
  kHybrid75,
};

// Every tunable of the decision layer, one home each. The frontier presets override the
// frontier cost weights (their alpha); everything else applies as given.
struct StrategyOptions {
  ViewpointOptions viewpoints = ViewpointOptions::ForPolygonMap();
  SceamMemoryOptions memory;
  CompletionOptions completion;
  IsceamOptions isceam;
  FrontierStrategyOptions frontier;
  GoalPlanningOptions goals;
};

// The options for a map of scan polygons. Those come buffered by the mapper
// (PolygonMapOptions::buffer_m); the viewpoints' own buffer is for a floor plan as drawn,
// and the two together close 0.8 m doors (a 10-room house: 99.5 -> 81.6 % of its area, 10
// -> 8 rooms).
StrategyOptions ForScanPolygons(StrategyOptions options);

// "sceam", "isceam", "nearest_frontier", "information_greedy", "hybrid25", "hybrid50",
// "hybrid75"; an unknown name is an InputError on field "strategy".
Result<StrategyPreset> ParseStrategyPreset(std::string_view name);
std::string_view ToString(StrategyPreset preset);

std::unique_ptr<ExplorationStrategy> MakeStrategy(StrategyPreset preset,
                                                  const StrategyOptions& options);

}  // namespace sceam
