// One exploration decision on a half-explored house, stage by stage: house_seed4 (12
// rooms) rasterised at 0.05 m into a 600 x 600 grid (30 m x 30 m, the rest unknown), the
// part east of x = 12.6 m unknown and a 1.5 m band before it uncertain (p = 0.4, seen
// once), the polygon map the known part, a trajectory through the two south-west rooms.
// Buffers are reused across iterations where the API allows; quote medians:
//   build/bin/decision_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <ctime>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>

#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/frontier/wavefront_frontier_detector.hpp"
#include "sceam/grid/grid_raster.hpp"
#include "sceam/io/floor_plan_json.hpp"
#include "sceam/io/raster_floor_plan.hpp"
#include "sceam/planning/grid_search.hpp"
#include "sceam/polygon/polygon_ops.hpp"
#include "sceam/tsp/ant_colony.hpp"
#include "sceam/tsp/held_karp.hpp"

namespace sceam {
namespace {

constexpr double kKnownUpToX = 12.6;

MultiPolygon LoadPlan() {
  std::ifstream file(std::string(SCEAM_SHARED_DIR) + "/anchors/plans/house_seed4.json");
  std::stringstream text;
  text << file.rdbuf();
  Result<FloorPlan> parsed = ParseFloorPlanJson(text.str());
  if (!parsed) std::abort();
  return parsed->regions;
}

// Sutherland–Hodgman against the half-plane x <= max_x, ring by ring; Normalize removes
// the slivers a ring that leaves and re-enters the half-plane leaves on its edge.
MultiPolygon ClipWest(const MultiPolygon& plan, double max_x) {
  auto clip = [max_x](const Ring& ring) {
    Ring out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& a = ring[i];
      const Point2& b = ring[(i + 1) % ring.size()];
      if (a.x() <= max_x) out.push_back(a);
      if ((a.x() <= max_x) != (b.x() <= max_x)) {
        out.emplace_back(max_x, a.y() + (max_x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
      }
    }
    return out;
  };
  MultiPolygon clipped;
  for (const Polygon& polygon : plan) {
    Polygon part{clip(polygon.outer), {}};
    for (const Ring& hole : polygon.holes) {
      Ring clipped_hole = clip(hole);
      if (clipped_hole.size() >= 3) part.holes.push_back(std::move(clipped_hole));
    }
    if (part.outer.size() >= 3) clipped.push_back(std::move(part));
  }
  return Normalize(clipped);
}

// The plan's raster placed on a 600 x 600 canvas of unknown cells.
PlanningGrid OnCanvas(const PlanningGrid& plan_grid) {
  PlanningGrid canvas = MakePlanningGrid(600, 600, plan_grid.resolution_m,
                                         plan_grid.origin - Point2(2.0, 8.0), kUnknownCell);
  for (int y = 0; y < plan_grid.height; ++y) {
    for (int x = 0; x < plan_grid.width; ++x) {
      const GridCoord cell = canvas.CellAt(plan_grid.CellCenter({x, y}));
      if (canvas.Contains(cell))
        canvas.values[canvas.Index(cell)] = plan_grid.values[plan_grid.Index({x, y})];
    }
  }
  return canvas;
}

struct Scene {
  MultiPolygon polygons;
  PlanningGrid grid;
  std::vector<Point2> nodes;
  Pose2 robot{7.0, 3.0, 0.0};
};

Scene HalfExplored() {
  const MultiPolygon plan = LoadPlan();
  Scene scene;
  scene.polygons = ClipWest(plan, kKnownUpToX);
  PlanningGrid grid = RasterizeFloorPlan(plan, 0.05);
  FillOutside(grid,
              {Polygon{Ring{{-10, -10}, {kKnownUpToX, -10}, {kKnownUpToX, 30}, {-10, 30}}, {}}},
              kUnknownCell);
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    const double x =
        grid.CellCenter({static_cast<int>(i % grid.width), static_cast<int>(i / grid.width)}).x();
    if (grid.values[i] == kFreeCell && x > kKnownUpToX - 1.5) grid.values[i] = 40;
  }
  scene.grid = OnCanvas(grid);
  for (double x = 1.0; x <= 7.0; x += 0.1) scene.nodes.emplace_back(x, 3.0);
  return scene;
}

Scene FullyKnown() {
  Scene scene;
  scene.polygons = LoadPlan();
  scene.grid = OnCanvas(RasterizeFloorPlan(scene.polygons, 0.05));
  scene.robot = Pose2{2.0, 3.0, 0.0};
  return scene;
}

// ipa's office_g (2,850 m², 36 rooms on an L of corridors) fully known and nothing
// visited, the robot on its first viewpoint: the largest decision that floor can ask.
Scene OfficeFloor() {
  std::ifstream file(std::string(SCEAM_SHARED_DIR) +
                         "/data/room_segmentation/ipa_room_segmentation/office_g/office_g.png",
                     std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)),
                                        std::istreambuf_iterator<char>());
  MapMetadata bare;  // as the simulator reads a bare image: free is grey >= 250
  bare.resolution_m = 0.05;
  bare.free_thresh = 5.5 / 255.0;
  Result<MultiPolygon> parsed = ParseRasterFloorPlan(bytes, bare);
  if (!parsed) std::abort();
  Scene scene;
  scene.polygons = *parsed;
  scene.grid = RasterizeFloorPlan(scene.polygons, 0.05);
  const std::vector<Point2> viewpoints =
      DetectViewpoints(scene.polygons, ViewpointOptions::ForPolygonMap()).viewpoints;
  if (viewpoints.empty()) std::abort();
  scene.robot = Pose2{viewpoints.front().x(), viewpoints.front().y(), 0.0};
  return scene;
}

const Scene& HalfScene() {
  static const Scene scene = HalfExplored();
  return scene;
}

// This thread's CPU time: the machines are shared, and a stage's wall time there says
// more about the neighbours than about the stage.
double ThreadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

// Reports each stage's mean CPU time in ms beside the whole decision's, and the plan's size.
void Decision(benchmark::State& state, StrategyPreset preset, const Scene& scene,
              const StrategyOptions& options) {
  const std::unique_ptr<ExplorationStrategy> strategy = MakeStrategy(preset, options);
  std::map<std::string, double> stage_ms;
  double stage_start = 0.0;
  auto on_stage_done = [&](std::string_view stage) {
    const double now = ThreadCpuMs();
    stage_ms[std::string(stage)] += now - stage_start;
    stage_start = now;
  };
  Plan plan;
  for (auto _ : state) {
    StrategyState memory;
    stage_start = ThreadCpuMs();
    plan = strategy->Decide(MapView{scene.polygons, scene.grid, scene.nodes}, scene.robot, memory,
                            on_stage_done);
    benchmark::DoNotOptimize(plan);
  }
  state.counters["candidates"] = static_cast<double>(plan.candidates.size());
  state.counters["goals"] = static_cast<double>(plan.goals.size());
  state.counters["aco"] = plan.order_method == OrderMethod::kAntColony ? 1.0 : 0.0;
  for (const auto& [stage, total] : stage_ms) {
    state.counters[stage + "_ms"] = total / static_cast<double>(state.iterations());
  }
}

void BM_SceamHalfHouse(benchmark::State& state) {
  Decision(state, StrategyPreset::kSceam, HalfScene(), StrategyOptions{});
}
void BM_IsceamHalfHouse(benchmark::State& state) {
  Decision(state, StrategyPreset::kIsceam, HalfScene(), StrategyOptions{});
}
void BM_NearestFrontierHalfHouse(benchmark::State& state) {
  Decision(state, StrategyPreset::kNearestFrontier, HalfScene(), StrategyOptions{});
}
// The whole house known and nothing visited: the method's viewpoints (15 on this plan)
// make the ant colony order the goals.
void BM_SceamWholeHouseMethodViewpoints(benchmark::State& state) {
  static const Scene scene = FullyKnown();
  StrategyOptions options;
  options.viewpoints = ViewpointOptions::Method();
  Decision(state, StrategyPreset::kSceam, scene, options);
}

void BM_SceamOfficeFloor(benchmark::State& state) {
  static const Scene scene = OfficeFloor();
  Decision(state, StrategyPreset::kSceam, scene, StrategyOptions{});
}

void BM_TraversabilityGrid(benchmark::State& state) {
  for (auto _ : state) {
    TraversabilityGrid grid(HalfScene().grid, PathPlanningOptions{});
    benchmark::DoNotOptimize(grid);
  }
}

void BM_DijkstraFlood(benchmark::State& state) {
  const TraversabilityGrid grid(HalfScene().grid, PathPlanningOptions{});
  GridSearch search(grid);
  const int source = *grid.NearestTraversable(HalfScene().robot.Translation(), 0.5);
  for (auto _ : state) search.Dijkstra(source);
  state.counters["settled"] = static_cast<double>(search.settled_count());
}

void BM_FrontierDetection(benchmark::State& state) {
  WavefrontFrontierDetector detector{FrontierDetectionOptions{}};
  std::size_t frontiers = 0;
  for (auto _ : state)
    frontiers = detector.Detect(HalfScene().grid, HalfScene().robot.Translation()).size();
  state.counters["frontiers"] = static_cast<double>(frontiers);
}

Eigen::MatrixXd RandomDistances(int nodes) {
  std::mt19937_64 random(1);
  std::vector<Point2> points;
  for (int i = 0; i < nodes; ++i) {
    points.emplace_back(20.0 * (random() >> 11) * 0x1.0p-53, 12.0 * (random() >> 11) * 0x1.0p-53);
  }
  Eigen::MatrixXd distances(nodes, nodes);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < nodes; ++j) distances(i, j) = (points[i] - points[j]).norm();
  }
  return distances;
}

void BM_HeldKarp(benchmark::State& state) {
  const Eigen::MatrixXd distances = RandomDistances(static_cast<int>(state.range(0)) + 1);
  for (auto _ : state) benchmark::DoNotOptimize(HeldKarpOpenPath(distances));
}

void BM_AntColony(benchmark::State& state) {
  const Eigen::MatrixXd distances = RandomDistances(static_cast<int>(state.range(0)) + 1);
  int iterations = 0;
  for (auto _ : state) {
    AntColonyResult result = AntColony(AntColonyOptions{}).Solve(distances);
    iterations = result.iterations;
    benchmark::DoNotOptimize(result);
  }
  state.counters["iterations"] = iterations;
}

BENCHMARK(BM_SceamHalfHouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IsceamHalfHouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NearestFrontierHalfHouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceamWholeHouseMethodViewpoints)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceamOfficeFloor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TraversabilityGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DijkstraFlood)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontierDetection)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HeldKarp)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AntColony)->Arg(15)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sceam

BENCHMARK_MAIN();
