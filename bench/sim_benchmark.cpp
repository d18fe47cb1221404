// The simulator's own costs, apart from the mapping and decisions it drives: one LIDAR
// scan of a generated house, one inflated map for the navigator, and a whole exploration
// of a 10-room house in process (the target: under 5 s of wall time).

#include <benchmark/benchmark.h>

#include "sceam/grid/grid_raster.hpp"
#include "sceam/simulation/exploration_run.hpp"
#include "sceam/simulation/house_generator.hpp"
#include "sceam/simulation/in_process_exploration_service.hpp"
#include "sceam/simulation/simulated_lidar.hpp"

namespace sceam {
namespace {

GeneratedHouse TenRoomHouse() {
  HouseOptions options;
  options.rooms = 10;
  options.seed = 3;
  return GenerateHouse(options);
}

void BM_LidarScan720(benchmark::State& state) {
  const World world(TenRoomHouse().free_space);
  SimulatedLidar lidar(world.walls(), LidarOptions{});
  const Pose2 start = world.DefaultStart();
  std::uint64_t seq = 0;
  for (auto _ : state) benchmark::DoNotOptimize(lidar.Scan(start, 0.0, seq++));
}
BENCHMARK(BM_LidarScan720)->Unit(benchmark::kMicrosecond);

void BM_NavigatorMapUpdate(benchmark::State& state) {
  const GeneratedHouse house = TenRoomHouse();
  const PlanningGrid map = RasterizeFloorPlan(house.free_space, 0.05);
  const World world(house.free_space);
  Navigator navigator(NavigatorOptions{}, DriveOptions{});
  double now = 0.0;
  for (auto _ : state) {
    navigator.SetGoal({1.0, 1.0}, {}, world.DefaultStart().Translation(), now);
    navigator.UpdateMap(map, world.DefaultStart(), now);
    now += 10.0;
  }
}
BENCHMARK(BM_NavigatorMapUpdate)->Unit(benchmark::kMillisecond);

void BM_ExploreTenRoomHouse(benchmark::State& state) {
  const World world(TenRoomHouse().free_space);
  const auto preset = static_cast<StrategyPreset>(state.range(0));
  double sim_time = 0.0;
  for (auto _ : state) {
    InProcessExplorationService service(MapperOptions{}, preset, StrategyOptions{});
    ExplorationRunOptions options;
    options.Seed(1);
    ExplorationRun run(world, service, options);
    sim_time = run.Run().sim_time_s;
  }
  state.counters["sim_s"] = sim_time;
}
BENCHMARK(BM_ExploreTenRoomHouse)
    ->Arg(static_cast<int>(StrategyPreset::kSceam))
    ->Arg(static_cast<int>(StrategyPreset::kIsceam))
    ->Arg(static_cast<int>(StrategyPreset::kNearestFrontier))
    ->Arg(static_cast<int>(StrategyPreset::kHybrid50))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace sceam

BENCHMARK_MAIN();
