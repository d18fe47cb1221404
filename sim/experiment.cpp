#include "experiment.hpp"

#include <chrono>
#include <cstdio>
#include <utility>

#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/simulation/in_process_exploration_service.hpp"
#include "session_settings.hpp"

namespace sceam::sim {

const std::vector<std::uint8_t>& ExplorableMemo::Get(const World& world, double resolution_m,
                                                     const Point2& start,
                                                     const ExplorableOptions& options) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const std::unique_ptr<Entry>& entry : entries_) {
    if (entry->resolution_m == resolution_m && entry->start == start && entry->options == options) {
      return entry->cells;
    }
  }
  entries_.push_back(std::make_unique<Entry>(Entry{
      resolution_m, start, options,
      ExplorableCells(world, CoverageTruth(world.free_space(), resolution_m), start, options)}));
  return entries_.back()->cells;
}

ExperimentPlan PrepareExperimentPlan(std::string name, MultiPolygon free_space, RoomMap rooms,
                                     std::string room_truth) {
  ExperimentPlan plan;
  plan.name = std::move(name);
  plan.room_truth = std::move(room_truth);
  plan.truth_viewpoints = DetectViewpoints(free_space, ViewpointOptions::Defaults()).viewpoints;
  plan.world = std::make_shared<const World>(std::move(free_space), std::move(rooms));
  return plan;
}

Result<Valid> ValidateStart(const ExperimentPlan& plan, const ExperimentSettings& settings) {
  if (!settings.run.start) return Valid{};
  const Pose2& start = *settings.run.start;
  if (!plan.world->Fits(start.Translation(), settings.run.drive.body_radius_m)) {
    char point[64];
    std::snprintf(point, sizeof point, "(%g, %g)", start.x, start.y);
    return InputError{"--start", std::string(point) + " leaves no room for the robot in " +
                                     plan.name + "'s free space"};
  }
  return Valid{};
}

ExperimentResult RunExperiment(const ExperimentPlan& plan, const ExperimentSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentSettings seeded = settings;
  seeded.run.Seed(settings.seed);
  seeded.strategy_options.viewpoints.sampling.seed = settings.seed;
  // The robot plans its paths as the strategy reaches its goals.
  seeded.run.navigator.planning = seeded.strategy_options.goals.paths;
  // The ceiling is this robot's: its body, its planner, its LIDAR.
  seeded.metrics.explorable.paths = seeded.run.navigator.planning;
  seeded.metrics.explorable.range_max_m = seeded.run.lidar.range_max_m;
  seeded.metrics.explorable.beams = seeded.run.lidar.beams;
  std::unique_ptr<ExplorationService> service =
      seeded.make_service ? seeded.make_service(seeded)
                          : std::make_unique<InProcessExplorationService>(
                                seeded.mapper, seeded.strategy, seeded.strategy_options);
  TimedExplorationService timed(*service);
  ExplorationRun run(*plan.world, timed, seeded.run);

  ExperimentResult result;
  result.plan = plan.name;
  result.strategy = settings.strategy;
  result.seed = settings.seed;
  result.config = SessionConfigOf(seeded);
  result.record = run.Run();
  Result<PlanningGrid> map = service->Occupancy();
  Result<MultiPolygon> polygons = service->Polygons();
  if (map && polygons) {
    result.final_map = std::move(map).value();
    result.final_polygons = std::move(polygons).value();
  } else {
    result.error = !map ? map.error().ToString() : polygons.error().ToString();
  }
  const std::vector<std::uint8_t>* explorable = nullptr;
  if (plan.explorable && result.final_map.resolution_m > 0.0) {
    explorable =
        &plan.explorable->Get(*plan.world, result.final_map.resolution_m,
                              result.record.start.Translation(), seeded.metrics.explorable);
  }
  result.metrics = ComputeRunMetrics(*plan.world, result.record, result.final_map,
                                     plan.truth_viewpoints, seeded.metrics, explorable);
  result.timings = timed.timings();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sceam::sim
