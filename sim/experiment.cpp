#include "experiment.hpp"

#include <chrono>
#include <cstdio>
#include <utility>

#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/simulation/in_process_exploration_service.hpp"

namespace sceam::sim {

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
  result.record = run.Run();
  Result<PlanningGrid> map = service->Occupancy();
  Result<MultiPolygon> polygons = service->Polygons();
  if (map && polygons) {
    result.final_map = std::move(map).value();
    result.final_polygons = std::move(polygons).value();
  } else {
    result.error = !map ? map.error().ToString() : polygons.error().ToString();
  }
  result.metrics = ComputeRunMetrics(*plan.world, result.record, result.final_map,
                                     plan.truth_viewpoints, seeded.metrics);
  result.timings = timed.timings();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sceam::sim
