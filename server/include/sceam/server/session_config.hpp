#pragma once

// A session's configuration: core's per-component options, parsed once when the session
// is created and stored with it complete, so that a restart replays with the same
// settings even if core's defaults change.

#include <cstddef>

#include <nlohmann/json.hpp>

#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

// The decision layer's settings: the strategy a plan uses unless the request names
// another, and every strategy's options (the visibility mesh's are `viewpoints`).
struct ExplorationConfig {
  StrategyPreset strategy = StrategyPreset::kSceam;
  SceamMemoryOptions memory;
  CompletionOptions completion;
  IsceamOptions isceam;
  FrontierStrategyOptions frontier;
  GoalPlanningOptions goals;
};

struct SessionConfig {
  ViewpointOptions viewpoints = ViewpointOptions::Defaults();
  MapperOptions mapping;  // the sensor offset lives here
  ExplorationConfig exploration;

  StrategyOptions Strategy() const;
  // Its inverse: every strategy option but the preset (exploration.strategy).
  void SetStrategy(const StrategyOptions& options);
};

// `config` of POST /v1/sessions: absent keys keep core's defaults, unknown keys are a
// 400, values out of range a 422. max_grid_cells is the daemon's cap on
// mapping.grid.max_cells (a default above it is lowered to it).
SessionConfig DecodeSessionConfig(const JsonReader* config, std::size_t max_grid_cells);
// The same, absent keys keeping `defaults` instead of core's (sceam-sim's --config starts
// from the simulator's own options).
SessionConfig DecodeSessionConfig(const JsonReader* config, std::size_t max_grid_cells,
                                  SessionConfig defaults);
nlohmann::json EncodeSessionConfig(const SessionConfig& config);
// The journal's stored form (complete; no cap applies).
SessionConfig DecodeStoredConfig(const nlohmann::json& config);

}  // namespace sceam::server
