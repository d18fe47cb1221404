#pragma once

// metrics.json of a run. Everything outside "wall_clock" is a function of the plan, the
// strategy and the seed, and repeats exactly; "wall_clock" holds what a clock measured.

#include <nlohmann/json.hpp>

#include "experiment.hpp"

namespace sceam::sim {

nlohmann::json MetricsToJson(const RunMetrics& metrics);
nlohmann::json WallClockToJson(const ExperimentResult& result);
// The whole file: plan, strategy, seed, config, metrics, goals, truth and wall_clock.
nlohmann::json ExperimentToJson(const ExperimentPlan& plan, const ExperimentResult& result);

}  // namespace sceam::sim
