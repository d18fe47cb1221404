#include "bench_charts.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "bench_summary.hpp"
#include "run_outputs.hpp"
#include "sceam/render/bar_chart.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam::sim {
namespace {

struct ChartedMetric {
  const char* key;  // a BenchColumns key
  const char* file;
  const char* title;
  const char* y_label;
  std::optional<double> ceiling;  // whiskers stop at the metric's largest possible value
};

constexpr ChartedMetric kChartedMetrics[] = {
    {"area_explored_percent", "area_explored", "Area explored", "area %", 100.0},
    {"path_length_m", "path_length", "Path length", "path m", std::nullopt},
    {"sim_time_s", "sim_time", "Simulated time", "sim s", std::nullopt},
    {"rooms_visited_percent", "rooms_visited", "Rooms visited", "rooms %", 100.0},
};

}  // namespace

std::vector<BenchChart> BenchCharts(const std::vector<ExperimentResult>& results,
                                    const std::vector<StrategyPreset>& strategies) {
  const std::vector<MetricColumn> columns = BenchColumns();
  std::vector<BenchChart> charts;
  for (const ChartedMetric& metric : kChartedMetrics) {
    const auto column = std::find_if(columns.begin(), columns.end(),
                                     [&](const MetricColumn& c) { return c.key == metric.key; });
    if (column == columns.end()) continue;
    BarChart chart;
    chart.title = metric.title;
    chart.subtitle = "mean per strategy, whiskers +-1 standard deviation over its runs";
    chart.y_label = metric.y_label;
    chart.decimals = column->decimals;
    bool any = false;
    for (StrategyPreset strategy : strategies) {
      std::vector<const ExperimentResult*> runs;
      for (const ExperimentResult& result : results) {
        if (result.strategy == strategy) runs.push_back(&result);
      }
      const MetricStatistics statistics = Summarise(runs, *column);
      Bar bar{std::string(ToString(strategy)), std::nullopt, std::nullopt, std::nullopt};
      if (statistics.count > 0) {
        any = true;
        bar.value = statistics.mean;
        // All four metrics are non-negative; a whisker below zero would stretch the axis
        // for values that cannot occur.
        bar.low = std::max(0.0, statistics.mean - statistics.spread);
        bar.high = statistics.mean + statistics.spread;
        if (metric.ceiling) bar.high = std::min(*bar.high, *metric.ceiling);
      }
      chart.bars.push_back(std::move(bar));
    }
    if (!any) continue;
    // Wide enough for strategy names such as "information_greedy" at a readable size.
    const int width = std::clamp(60 + 140 * static_cast<int>(strategies.size()), 800, 4096);
    const Result<RgbImage> image = DrawBarChart(chart, {.width_px = width, .height_px = 480});
    if (!image) continue;  // the default size always fits; nothing a user could fix
    charts.push_back({std::string("charts/") + metric.file + ".png", EncodePng(*image)});
  }
  return charts;
}

Result<Valid> WriteBenchCharts(const std::string& directory,
                               const std::vector<ExperimentResult>& results,
                               const std::vector<StrategyPreset>& strategies) {
  for (const BenchChart& chart : BenchCharts(results, strategies)) {
    const std::filesystem::path path = std::filesystem::path(directory) / chart.file;
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    if (error)
      return InputError{path.parent_path().string(), "cannot be created: " + error.message()};
    if (Result<Valid> written = WriteTextFile(path.string(), chart.png); !written) return written;
  }
  return Valid{};
}

}  // namespace sceam::sim
