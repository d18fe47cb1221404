// Mapping from the shared CARMEN logs: pose + grid throughput and trajectory error under
// the seeded drift model, and the polygon map's update cost on its own.
//   build-*/bin/mapping_benchmark [--benchmark_filter=...]
// Counters: scans_per_second (pose + grid), rms_m (corrected vs the log's poses),
// rms_no_icp_m (the drifted odometry alone), rejected (matches that fell back to odometry).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sceam/io/carmen_log.hpp"
#include "sceam/mapping/carmen_replay.hpp"
#include "sceam/mapping/mapper.hpp"
#include "sceam/mapping/odometry_drift.hpp"
#include "sceam/mapping/polygon_map.hpp"

namespace {

using sceam::CarmenLog;

const char* const kLogs[] = {"mit-csail.clf", "aces-corrected.log",
                             "freiburg-079-corrected.prefix.log"};

// Parsed once per process; the parse is not what is measured.
const CarmenLog& Log(int index) {
  static std::map<int, CarmenLog> logs;
  auto it = logs.find(index);
  if (it == logs.end()) {
    std::ifstream file(std::string(SCEAM_SHARED_DIR) + "/data/laser_logs/" + kLogs[index]);
    std::ostringstream text;
    text << file.rdbuf();
    it = logs.emplace(index, sceam::ParseCarmenLog(text.str())).first;
  }
  return it->second;
}

sceam::MapperOptions OptionsFor(const CarmenLog& log) {
  sceam::MapperOptions options;
  options.sensor_offset = sceam::CarmenSensorOffset(log);
  return options;
}

std::vector<sceam::Pose2> Poses(const sceam::Mapper& mapper) {
  std::vector<sceam::Pose2> poses;
  for (const sceam::TrajectoryPose& pose : mapper.trajectory().poses()) poses.push_back(pose.pose);
  return poses;
}

void BM_PoseAndGrid(benchmark::State& state) {
  const CarmenLog& log = Log(static_cast<int>(state.range(0)));
  const sceam::OdometryDriftOptions drift{.seed = 1};
  state.SetLabel(kLogs[state.range(0)]);
  double rms = 0.0;
  std::size_t rejected = 0;
  for (auto _ : state) {
    sceam::Mapper mapper(OptionsFor(log));
    const sceam::CarmenReplayResult result = sceam::ReplayCarmenLog(log, mapper, drift);
    state.PauseTiming();
    rms = sceam::RmsPositionError(Poses(mapper), result.reference);
    rejected = mapper.rejected_matches();
    state.ResumeTiming();
  }
  // The drifted odometry on its own, against the same reference.
  sceam::OdometryDrift replay(drift);
  std::vector<sceam::Pose2> odometry, reference;
  for (const sceam::CarmenScan& scan : log.scans) {
    odometry.push_back(replay.Apply(scan.odometry));
    reference.push_back(scan.laser_pose * sceam::CarmenSensorOffset(log).Inverse());
  }
  const auto scans = static_cast<double>(log.scans.size());
  state.counters["scans_per_second"] =
      benchmark::Counter(scans, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rms_m"] = rms;
  state.counters["rms_no_icp_m"] = sceam::RmsPositionError(odometry, reference);
  state.counters["rejected"] = static_cast<double>(rejected);
}
BENCHMARK(BM_PoseAndGrid)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The keyframe rings of a drift-free replay, and the polygon map they build.
struct PolygonInput {
  std::vector<sceam::Ring> rings;
  sceam::PolygonMapOptions options;
};

const PolygonInput& Polygons(int index) {
  static std::map<int, PolygonInput> inputs;
  auto it = inputs.find(index);
  if (it != inputs.end()) return it->second;
  const CarmenLog& log = Log(index);
  sceam::Mapper mapper(OptionsFor(log));
  sceam::ReplayCarmenLog(log, mapper);
  PolygonInput input;
  sceam::PolygonMap map(input.options);
  const std::vector<sceam::TrajectoryPose>& poses = mapper.trajectory().poses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const sceam::Pose2 sensor = poses[i].pose * mapper.options().sensor_offset;
    if (map.AddScan(log.scans[i].scan, sensor)) {
      input.rings.push_back(
          sceam::ScanPolygon(log.scans[i].scan, sensor, input.options.max_range_m));
    }
  }
  return inputs.emplace(index, std::move(input)).first->second;
}

// The map built keyframe by keyframe, one union each, as an eager map would: mean and
// worst cost of one update and the vertex count it ends with.
void BM_PolygonUnionSequential(benchmark::State& state) {
  const PolygonInput& input = Polygons(static_cast<int>(state.range(0)));
  state.SetLabel(kLogs[state.range(0)]);
  double worst_ms = 0.0, total_ms = 0.0;
  sceam::MultiPolygon map;
  std::size_t max_vertices = 0;
  for (auto _ : state) {
    map.clear();
    worst_ms = total_ms = 0.0;
    max_vertices = 0;
    for (const sceam::Ring& ring : input.rings) {
      const auto start = std::chrono::steady_clock::now();
      map = sceam::UniteScanPolygons(map, {ring}, input.options);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      worst_ms = std::max(worst_ms, ms);
      total_ms += ms;
      max_vertices = std::max(max_vertices, sceam::VertexCount(map));
    }
  }
  state.counters["keyframes"] = static_cast<double>(input.rings.size());
  state.counters["mean_union_ms"] = total_ms / static_cast<double>(input.rings.size());
  state.counters["worst_union_ms"] = worst_ms;
  state.counters["vertices"] = static_cast<double>(sceam::VertexCount(map));
  state.counters["max_vertices"] = static_cast<double>(max_vertices);
  state.counters["area_m2"] = sceam::Area(map);
}
BENCHMARK(BM_PolygonUnionSequential)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The lazy map's catch-up: every keyframe of the log united in one batch.
void BM_PolygonUnionBatch(benchmark::State& state) {
  const PolygonInput& input = Polygons(static_cast<int>(state.range(0)));
  state.SetLabel(kLogs[state.range(0)]);
  sceam::MultiPolygon map;
  for (auto _ : state) {
    map = sceam::UniteScanPolygons({}, input.rings, input.options);
    benchmark::DoNotOptimize(map);
  }
  state.counters["keyframes"] = static_cast<double>(input.rings.size());
  state.counters["vertices"] = static_cast<double>(sceam::VertexCount(map));
}
BENCHMARK(BM_PolygonUnionBatch)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
