#include "bench_charts.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sceam::sim {
namespace {

ExperimentResult FakeRun(StrategyPreset strategy, double area, std::optional<double> rooms) {
  ExperimentResult result;
  result.plan = "plan";
  result.strategy = strategy;
  result.metrics.area_explored = area;
  result.metrics.path_length_m = 10.0 * area;
  result.metrics.sim_time_s = 100.0 * area;
  result.metrics.rooms_visited_fraction = rooms;
  result.metrics.stop_reason = "explored";
  return result;
}

std::vector<std::string> Files(const std::vector<BenchChart>& charts) {
  std::vector<std::string> files;
  for (const BenchChart& chart : charts) files.push_back(chart.file);
  return files;
}

// Width and height from the PNG's IHDR chunk (big-endian, right after the signature).
std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& png) {
  auto word = [&](std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<std::uint8_t>(png[at + i]);
    return value;
  };
  return {word(16), word(20)};
}

TEST(BenchChartsTest, OneChartPerMetricBesideTheSummary) {
  const std::vector<StrategyPreset> strategies = {StrategyPreset::kSceam,
                                                  StrategyPreset::kNearestFrontier};
  const std::vector<ExperimentResult> results = {
      FakeRun(StrategyPreset::kSceam, 0.9, 1.0), FakeRun(StrategyPreset::kSceam, 0.8, 0.5),
      FakeRun(StrategyPreset::kNearestFrontier, 0.7, {})};
  const std::vector<BenchChart> charts = BenchCharts(results, strategies);
  EXPECT_EQ(Files(charts),
            (std::vector<std::string>{"charts/area_explored.png", "charts/path_length.png",
                                      "charts/sim_time.png", "charts/rooms_visited.png"}));
  for (const BenchChart& chart : charts) {
    ASSERT_GT(chart.png.size(), 24u) << chart.file;
    EXPECT_EQ(chart.png.substr(0, 8), "\x89PNG\r\n\x1a\n") << chart.file;
    EXPECT_EQ(PngSize(chart.png), std::make_pair(800u, 480u)) << chart.file;
  }
}

TEST(BenchChartsTest, NoRoomChartWithoutRoomGroundTruth) {
  const std::vector<ExperimentResult> results = {FakeRun(StrategyPreset::kSceam, 0.9, {})};
  EXPECT_EQ(Files(BenchCharts(results, {StrategyPreset::kSceam})),
            (std::vector<std::string>{"charts/area_explored.png", "charts/path_length.png",
                                      "charts/sim_time.png"}));
}

TEST(BenchChartsTest, ManyStrategiesWidenTheChart) {
  const std::vector<StrategyPreset> strategies = {StrategyPreset::kSceam,
                                                  StrategyPreset::kIsceam,
                                                  StrategyPreset::kNearestFrontier,
                                                  StrategyPreset::kHybrid25,
                                                  StrategyPreset::kHybrid50,
                                                  StrategyPreset::kHybrid75,
                                                  StrategyPreset::kInformationGreedy};
  std::vector<ExperimentResult> results;
  for (StrategyPreset strategy : strategies) results.push_back(FakeRun(strategy, 0.5, 0.5));
  const std::vector<BenchChart> charts = BenchCharts(results, strategies);
  ASSERT_FALSE(charts.empty());
  EXPECT_EQ(PngSize(charts[0].png).first, 60u + 140u * 7u);
}

}  // namespace
}  // namespace sceam::sim
