#include "sceam/server/session_config.hpp"

#include <algorithm>
#include <utility>

#include "sceam/server/mapping_option_fields.hpp"
#include "sceam/server/option_visitors.hpp"
#include "sceam/server/strategy_option_fields.hpp"
#include "sceam/server/viewpoint_option_fields.hpp"

namespace sceam::server {

template <typename V>
void VisitFields(V& v, ExplorationConfig& config) {
  v.Choice("strategy", config.strategy, kStrategyPresets);
  v.Object("memory", config.memory);
  v.Object("completion", config.completion);
  v.Object("isceam", config.isceam);
  v.Object("frontier", config.frontier);
  v.Object("goals", config.goals);
}

template <typename V>
void VisitFields(V& v, SessionConfig& config) {
  v.Object("viewpoints", config.viewpoints);
  v.Object("mapping", config.mapping);
  v.Object("exploration", config.exploration);
}

StrategyOptions SessionConfig::Strategy() const {
  StrategyOptions options;
  options.viewpoints = viewpoints;
  options.memory = exploration.memory;
  options.completion = exploration.completion;
  options.isceam = exploration.isceam;
  options.frontier = exploration.frontier;
  options.goals = exploration.goals;
  return options;
}

void SessionConfig::SetStrategy(const StrategyOptions& options) {
  viewpoints = options.viewpoints;
  exploration.memory = options.memory;
  exploration.completion = options.completion;
  exploration.isceam = options.isceam;
  exploration.frontier = options.frontier;
  exploration.goals = options.goals;
}

namespace {

void CheckConsistency(const SessionConfig& config, const std::string& path) {
  auto field = [&](const char* name) {
    return path.empty() ? std::string(name) : path + "." + name;
  };
  const SamplingOptions& sampling = config.viewpoints.sampling;
  if (sampling.min_samples > sampling.max_samples) {
    throw ApiError::Unprocessable(
        field("viewpoints.sampling.min_samples"),
        "must not exceed max_samples (" + std::to_string(sampling.max_samples) + ")");
  }
  const OccupancyGridOptions& grid = config.mapping.grid;
  if (grid.free_threshold >= grid.occupied_threshold) {
    throw ApiError::Unprocessable(field("mapping.grid.free_threshold"),
                                  "must be below occupied_threshold");
  }
  if (grid.min_log_odds >= grid.max_log_odds) {
    throw ApiError::Unprocessable(field("mapping.grid.min_log_odds"), "must be below max_log_odds");
  }
  const InformativeMeshOptions& informative = config.exploration.isceam.informative;
  if (informative.p_low >= informative.p_high) {
    throw ApiError::Unprocessable(field("exploration.isceam.informative.p_low"),
                                  "must be below p_high");
  }
}

}  // namespace

SessionConfig DecodeSessionConfig(const JsonReader* config, std::size_t max_grid_cells) {
  return DecodeSessionConfig(config, max_grid_cells, SessionConfig{});
}

SessionConfig DecodeSessionConfig(const JsonReader* config, std::size_t max_grid_cells,
                                  SessionConfig defaults) {
  SessionConfig decoded = std::move(defaults);
  decoded.mapping.grid.max_cells = std::min(decoded.mapping.grid.max_cells, max_grid_cells);
  if (config == nullptr) return decoded;
  DecodeOptions(*config, decoded);
  CheckConsistency(decoded, config->path());
  if (decoded.mapping.grid.max_cells > max_grid_cells) {
    throw ApiError::Unprocessable(config->ChildPath("mapping.grid.max_cells"),
                                  "above this daemon's limit of " + std::to_string(max_grid_cells));
  }
  return decoded;
}

nlohmann::json EncodeSessionConfig(const SessionConfig& config) { return EncodeOptions(config); }

SessionConfig DecodeStoredConfig(const nlohmann::json& config) {
  SessionConfig decoded;
  DecodeOptions(JsonReader(config, "config"), decoded);
  return decoded;
}

}  // namespace sceam::server
