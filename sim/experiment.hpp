#pragma once

// One experiment = one plan, one strategy, one seed: build the service, explore, score.
// What `run` writes out and what `bench` repeats over plans, strategies and seeds. The
// service comes from a factory, so that the same experiment can run against a live sceamd
// (the REST implementation of ExplorationService) instead of in process.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sceam/common/result.hpp"
#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/server/session_config.hpp"
#include "sceam/simulation/exploration_run.hpp"
#include "sceam/simulation/run_metrics.hpp"
#include "sceam/simulation/world.hpp"
#include "timed_exploration_service.hpp"

namespace sceam::sim {

// A plan's explorable cells (ExplorableCells), computed by the first run that asks and
// handed to the others: they depend only on the world, the start, the map's resolution and
// the robot, the same for every strategy and seed of a bench, and cost a quarter of a
// second on a 10-room house. Thread-safe.
class ExplorableMemo {
 public:
  const std::vector<std::uint8_t>& Get(const World& world, double resolution_m, const Point2& start,
                                       const ExplorableOptions& options);

 private:
  struct Entry {
    double resolution_m;
    Point2 start;
    ExplorableOptions options;
    std::vector<std::uint8_t> cells;
  };
  std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;  // stable addresses for the callers
};

// A plan made ready once and shared (read-only) by every run on it, across threads.
struct ExperimentPlan {
  std::string name;
  std::string room_truth;  // where its rooms came from: generated, houseexpo, ipa, none
  std::shared_ptr<const World> world;
  std::vector<Point2> truth_viewpoints;  // DetectViewpoints of the complete plan
  std::shared_ptr<ExplorableMemo> explorable = std::make_shared<ExplorableMemo>();
};

ExperimentPlan PrepareExperimentPlan(std::string name, MultiPolygon free_space, RoomMap rooms,
                                     std::string room_truth);

struct ExperimentSettings {
  StrategyPreset strategy = StrategyPreset::kSceam;
  std::uint64_t seed = 1;
  ExplorationRunOptions run;
  MapperOptions mapper;
  StrategyOptions strategy_options;
  RunMetricsOptions metrics;
  // Empty: in process over core.
  std::function<std::unique_ptr<ExplorationService>(const ExperimentSettings&)> make_service;
};

struct ExperimentResult {
  std::string plan;
  StrategyPreset strategy = StrategyPreset::kSceam;
  std::uint64_t seed = 0;
  // The options the run used, as a session config: `--config` with it repeats the run.
  server::SessionConfig config;
  RunRecord record;
  RunMetrics metrics;
  ServiceTimings timings;  // wall clock: never compared between runs
  double wall_s = 0.0;
  PlanningGrid final_map;
  MultiPolygon final_polygons;
  std::string error;  // the service failed at the end (maps unavailable)
};

// An InputError on "--start" when a given start pose leaves no room for the robot's body.
Result<Valid> ValidateStart(const ExperimentPlan& plan, const ExperimentSettings& settings);

ExperimentResult RunExperiment(const ExperimentPlan& plan, const ExperimentSettings& settings);

}  // namespace sceam::sim
