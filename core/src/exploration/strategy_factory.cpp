#include "sceam/exploration/strategy_factory.hpp"

#include <array>
#include <string>
#include <utility>

#include "sceam/exploration/sceam_strategy.hpp"

namespace sceam {
namespace {

constexpr std::array<std::pair<StrategyPreset, std::string_view>, 7> kNames{{
    {StrategyPreset::kSceam, "sceam"},
    {StrategyPreset::kIsceam, "isceam"},
    {StrategyPreset::kNearestFrontier, "nearest_frontier"},
    {StrategyPreset::kInformationGreedy, "information_greedy"},
    {StrategyPreset::kHybrid25, "hybrid25"},
    {StrategyPreset::kHybrid50, "hybrid50"},
    {StrategyPreset::kHybrid75, "hybrid75"},
}};

// The alpha of a frontier preset: the weight of path length against frontier size.
double FrontierAlpha(StrategyPreset preset) {
  switch (preset) {
    case StrategyPreset::kNearestFrontier:
      return 1.0;
    case StrategyPreset::kInformationGreedy:
      return 0.0;
    case StrategyPreset::kHybrid25:
      return 0.25;
    case StrategyPreset::kHybrid50:
      return 0.5;
    case StrategyPreset::kHybrid75:
      return 0.75;
    case StrategyPreset::kSceam:
    case StrategyPreset::kIsceam:
      break;
  }
  return 0.0;
}

}  // namespace

Result<StrategyPreset> ParseStrategyPreset(std::string_view name) {
  for (const auto& [preset, preset_name] : kNames) {
    if (name == preset_name) return preset;
  }
  std::string expected;
  for (const auto& [preset, preset_name] : kNames) {
    expected += (expected.empty() ? "" : ", ") + std::string(preset_name);
  }
  return InputError{"strategy",
                    "unknown strategy '" + std::string(name) + "'; expected one of " + expected};
}

std::string_view ToString(StrategyPreset preset) {
  for (const auto& [candidate, name] : kNames) {
    if (candidate == preset) return name;
  }
  return "unknown";
}

StrategyOptions ForScanPolygons(StrategyOptions options) {
  options.viewpoints.prep.buffer_m = 0.0;
  return options;
}

std::unique_ptr<ExplorationStrategy> MakeStrategy(StrategyPreset preset,
                                                  const StrategyOptions& options) {
  switch (preset) {
    case StrategyPreset::kSceam:
      return std::make_unique<SceamStrategy>(options.viewpoints, options.memory, options.goals,
                                             options.completion);
    case StrategyPreset::kIsceam:
      return std::make_unique<IsceamStrategy>(options.viewpoints, options.memory, options.isceam,
                                              options.goals, options.completion);
    case StrategyPreset::kNearestFrontier:
    case StrategyPreset::kInformationGreedy:
    case StrategyPreset::kHybrid25:
    case StrategyPreset::kHybrid50:
    case StrategyPreset::kHybrid75: {
      FrontierStrategyOptions frontier = options.frontier;
      const FrontierStrategyOptions weights =
          FrontierStrategyOptions::Hybrid(FrontierAlpha(preset));
      frontier.potential_scale = weights.potential_scale;
      frontier.gain_scale = weights.gain_scale;
      return std::make_unique<FrontierStrategy>(frontier, options.goals);
    }
  }
  return nullptr;
}

}  // namespace sceam
