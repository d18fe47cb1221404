// The floor-plan viewpoint pipeline, stage by stage and whole, on the reference's
// house_seed0 — the plan the Python anchor (shared/anchors/python_ref) is timed on.
// Buffers are reused across iterations (page faults cost ~7 µs here); quote medians:
//   build/bin/viewpoint_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "sceam/common/allocator_tuning.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"
#include "sceam/gp/gaussian_process.hpp"
#include "sceam/io/floor_plan_json.hpp"
#include "sceam/io/raster_floor_plan.hpp"

namespace sceam {
namespace {

const MultiPolygon& HousePlan() {
  static const MultiPolygon plan = [] {
    std::ifstream file(std::string(SCEAM_SHARED_DIR) + "/anchors/plans/house_seed0.json");
    std::stringstream text;
    text << file.rdbuf();
    Result<FloorPlan> parsed = ParseFloorPlanJson(text.str());
    if (!parsed) std::abort();
    return parsed->regions;
  }();
  return plan;
}

std::vector<std::uint8_t> SharedFile(const std::string& path) {
  std::ifstream file(std::string(SCEAM_SHARED_DIR) + path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// A bare image: free is white (grey >= 250), as the simulator reads it.
MapMetadata BareImage() {
  MapMetadata map;
  map.resolution_m = 0.05;
  map.free_thresh = 5.5 / 255.0;
  return map;
}

// ipa_room_segmentation's office_g at 5 cm per pixel: 2 500 m², 36 rooms, 120 m across.
const MultiPolygon& OfficePlan() {
  static const MultiPolygon plan = [] {
    Result<MultiPolygon> parsed = ParseRasterFloorPlan(
        SharedFile("/data/room_segmentation/ipa_room_segmentation/office_g/office_g.png"),
        BareImage());
    if (!parsed) std::abort();
    return *parsed;
  }();
  return plan;
}

// Reading a SLAM image into a polygon: ipa's lab_b test map, whose free space holds 2,581
// clutter islands (26 s before the one-outer union skipped Clipper's tree; 0.58 s after).
void BM_TraceSlamImage(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes =
      SharedFile("/data/floorplans/ipa_test_maps_no_gt/lab_b.png");
  std::size_t holes = 0;
  for (auto _ : state) {
    Result<MultiPolygon> parsed = ParseRasterFloorPlan(bytes, BareImage());
    if (!parsed) std::abort();
    holes = parsed->front().holes.size();
    benchmark::DoNotOptimize(parsed->data());
  }
  state.counters["holes"] = static_cast<double>(holes);
}

ViewpointOptions MethodAt(int samples, int mesh, bool variance) {
  ViewpointOptions options = ViewpointOptions::Method();
  options.sampling.samples = samples;
  options.mesh.size = mesh;
  options.mesh.compute_variance = variance;
  return options;
}

// Reports each stage's mean time in ms as a counter beside the whole pipeline's.
void Pipeline(benchmark::State& state, const ViewpointOptions& options,
              const MultiPolygon& plan = HousePlan()) {
  using Clock = std::chrono::steady_clock;
  std::map<std::string, double> stage_ms;
  Clock::time_point stage_start;
  auto on_stage_done = [&](std::string_view stage) {
    const Clock::time_point now = Clock::now();
    stage_ms[std::string(stage)] +=
        std::chrono::duration<double, std::milli>(now - stage_start).count();
    stage_start = now;
  };
  std::size_t viewpoints = 0;
  for (auto _ : state) {
    stage_start = Clock::now();
    ViewpointResult result = DetectViewpoints(plan, options, std::nullopt, on_stage_done);
    viewpoints = result.viewpoints.size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["viewpoints"] = static_cast<double>(viewpoints);
  for (const auto& [stage, total] : stage_ms) {
    state.counters[stage + "_ms"] = total / static_cast<double>(state.iterations());
  }
}

void BM_MethodPreset(benchmark::State& state) { Pipeline(state, MethodAt(300, 100, false)); }
void BM_MethodPresetWithVariance(benchmark::State& state) {
  Pipeline(state, MethodAt(300, 100, true));
}
void BM_Method1000x500(benchmark::State& state) { Pipeline(state, MethodAt(1000, 500, false)); }
void BM_Method1000x500WithVariance(benchmark::State& state) {
  Pipeline(state, MethodAt(1000, 500, true));
}
void BM_Defaults(benchmark::State& state) { Pipeline(state, ViewpointOptions::Defaults()); }
void BM_DefaultsOfficeFloor(benchmark::State& state) {
  Pipeline(state, ViewpointOptions::Defaults(), OfficePlan());
}

// The mean prediction alone, the stage that dominates.
void BM_PredictMean(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const int size = static_cast<int>(state.range(1));
  const ViewpointResult fitted = DetectViewpoints(HousePlan(), MethodAt(samples, 2, false));
  GaussianProcess process(ViewpointOptions::Method().gp);
  Eigen::VectorXd targets = Eigen::Map<const Eigen::VectorXd>(
      fitted.training.depths.data(), static_cast<Eigen::Index>(fitted.training.depths.size()));
  process.Fit(fitted.training.points, targets);
  const MeshGrid grid{Bounds(fitted.prepared), size, size};
  MeshValues mean;
  for (auto _ : state) {
    process.PredictOnGrid(grid, mean, nullptr);
    benchmark::DoNotOptimize(mean.data());
  }
  state.counters["ns_per_kernel_entry"] = benchmark::Counter(
      static_cast<double>(samples) * size * size,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_MethodPreset)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MethodPresetWithVariance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Method1000x500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Method1000x500WithVariance)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Defaults)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultsOfficeFloor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TraceSlamImage)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PredictMean)->Args({300, 100})->Args({1000, 500})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sceam

int main(int argc, char** argv) {
  // As the Python anchor's bench does with MALLOC_MMAP_THRESHOLD_ and friends.
  sceam::TuneAllocatorForLargeBuffers();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
