#pragma once

// The bench's tables: per strategy, the mean and spread (sample standard deviation) of
// every metric over all its runs, as Markdown and CSV, and one CSV row per run. Metrics
// a run does not have (no room ground truth, no goals) are left out of that metric's mean,
// and the count says how many runs it covers.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment.hpp"

namespace sceam::sim {

struct MetricColumn {
  std::string key;     // CSV name
  std::string header;  // Markdown header
  int decimals = 2;
  std::function<std::optional<double>(const ExperimentResult&)> value;
};

// Every metric, in table order; wall-clock columns last.
std::vector<MetricColumn> BenchColumns();

struct MetricStatistics {
  double mean = 0.0;
  double spread = 0.0;
  int count = 0;
};

MetricStatistics Summarise(const std::vector<const ExperimentResult*>& runs,
                           const MetricColumn& column);

std::string BenchMarkdown(const std::vector<ExperimentResult>& results,
                          const std::vector<StrategyPreset>& strategies);
std::string BenchSummaryCsv(const std::vector<ExperimentResult>& results,
                            const std::vector<StrategyPreset>& strategies);
std::string BenchRunsCsv(const std::vector<ExperimentResult>& results);
// A row per plan (in the order of the results), a column per strategy: the means over its
// seeds of area explored, area of the explorable, rooms stood in and path length. Where a
// strategy fails is a plan, not a mean over plans.
std::string BenchByPlanMarkdown(const std::vector<ExperimentResult>& results,
                                const std::vector<StrategyPreset>& strategies);

}  // namespace sceam::sim
