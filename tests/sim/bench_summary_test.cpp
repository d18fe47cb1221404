#include "bench_summary.hpp"

#include <gtest/gtest.h>

namespace sceam::sim {
namespace {

ExperimentResult Result(StrategyPreset strategy, double area, double path,
                        std::optional<double> rooms) {
  ExperimentResult result;
  result.plan = "plan";
  result.strategy = strategy;
  result.metrics.area_explored = area;
  result.metrics.path_length_m = path;
  result.metrics.rooms_visited_fraction = rooms;
  result.metrics.stop_reason = "explored";
  return result;
}

MetricColumn Column(const std::string& key) {
  for (const MetricColumn& column : BenchColumns()) {
    if (column.key == key) return column;
  }
  ADD_FAILURE() << key;
  return {};
}

TEST(BenchSummaryTest, MeanAndSampleSpreadPerMetricSkippingMissingValues) {
  const std::vector<ExperimentResult> results = {
      Result(StrategyPreset::kSceam, 0.9, 10.0, 1.0), Result(StrategyPreset::kSceam, 1.0, 14.0, {}),
      Result(StrategyPreset::kNearestFrontier, 0.8, 20.0, 0.5)};
  const std::vector<const ExperimentResult*> sceam = {&results[0], &results[1]};
  const MetricStatistics area = Summarise(sceam, Column("area_explored_percent"));
  EXPECT_NEAR(area.mean, 95.0, 1e-9);
  EXPECT_NEAR(area.spread, std::sqrt(50.0), 1e-9);
  EXPECT_EQ(area.count, 2);
  const MetricStatistics rooms = Summarise(sceam, Column("rooms_visited_percent"));
  EXPECT_EQ(rooms.count, 1);
  EXPECT_DOUBLE_EQ(rooms.mean, 100.0);
  EXPECT_DOUBLE_EQ(rooms.spread, 0.0);
}

TEST(BenchSummaryTest, MarkdownHasARowPerStrategyAndCsvARowPerRun) {
  const std::vector<ExperimentResult> results = {Result(StrategyPreset::kSceam, 0.9, 10.0, 1.0),
                                                 Result(StrategyPreset::kHybrid50, 0.8, 20.0, {})};
  const std::string markdown =
      BenchMarkdown(results, {StrategyPreset::kSceam, StrategyPreset::kHybrid50});
  EXPECT_NE(markdown.find("| sceam | 1 | 90.0 ± 0.0 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| hybrid50 | 1 | 80.0 ± 0.0 |"), std::string::npos) << markdown;
  const std::string runs = BenchRunsCsv(results);
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 3);
  EXPECT_EQ(runs.rfind("plan,strategy,seed,stop_reason,area_explored_percent", 0), 0u);
  const std::string summary = BenchSummaryCsv(results, {StrategyPreset::kSceam});
  EXPECT_NE(summary.find("sceam,path_length_m,10.000000,0.000000,1"), std::string::npos);
}

TEST(BenchSummaryTest, ByPlanHasARowPerPlanWithEachStrategysMeans) {
  std::vector<ExperimentResult> results = {Result(StrategyPreset::kSceam, 0.9, 10.0, 1.0),
                                           Result(StrategyPreset::kSceam, 0.7, 14.0, 0.5),
                                           Result(StrategyPreset::kNearestFrontier, 0.8, 20.0, {})};
  ExperimentResult other = Result(StrategyPreset::kSceam, 0.5, 30.0, {});
  other.plan = "lab";
  results.push_back(other);
  for (ExperimentResult& result : results) {
    result.metrics.explorable_fraction = result.plan == "lab" ? 0.8 : 1.0;
    result.metrics.area_explored_of_explorable =
        result.metrics.area_explored / result.metrics.explorable_fraction;
  }
  const std::string table =
      BenchByPlanMarkdown(results, {StrategyPreset::kSceam, StrategyPreset::kNearestFrontier});
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;
  EXPECT_NE(table.find("| plan | 100.0 | 80.0 / 80.0 / 75 / 12.0 | 80.0 / 80.0 / – / 20.0 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| lab | 80.0 | 50.0 / 62.5 / – / 30.0 | – / – / – / – |"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace sceam::sim
