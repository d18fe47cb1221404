#pragma once

// PNG bar charts of the bench's table for a quick look at the strategies side by side:
// area explored, path length, simulated time and rooms visited, one chart per metric with
// a bar per strategy at its mean and a whisker of one standard deviation either side, the
// same numbers as summary.md.

#include <string>
#include <vector>

#include "experiment.hpp"
#include "sceam/common/result.hpp"

namespace sceam::sim {

struct BenchChart {
  std::string file;  // relative to the bench's output directory, e.g. "charts/area_explored.png"
  std::string png;
};

// A metric no run has (rooms visited without room ground truth) gets no chart.
std::vector<BenchChart> BenchCharts(const std::vector<ExperimentResult>& results,
                                    const std::vector<StrategyPreset>& strategies);

// Writes BenchCharts under `directory`, creating its charts/ folder.
Result<Valid> WriteBenchCharts(const std::string& directory,
                               const std::vector<ExperimentResult>& results,
                               const std::vector<StrategyPreset>& strategies);

}  // namespace sceam::sim
