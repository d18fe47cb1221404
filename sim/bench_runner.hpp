#pragma once

// Runs every (plan, strategy, seed) experiment of a bench on `jobs` threads. Each job owns
// its service and robot; plans are shared read-only. Results come back in job order
// (plans, then strategies, then seeds), whatever order the threads finish in, so the
// tables do not depend on --jobs.

#include <cstdint>
#include <functional>
#include <vector>

#include "experiment.hpp"

namespace sceam::sim {

struct BenchSpec {
  std::vector<StrategyPreset> strategies;
  int runs = 10;
  std::uint64_t first_seed = 1;  // run k uses first_seed + k
  int jobs = 1;
  ExperimentSettings settings;  // strategy and seed are set per job
};

std::vector<ExperimentResult> RunBench(
    const std::vector<ExperimentPlan>& plans, const BenchSpec& spec,
    const std::function<void(const ExperimentResult&)>& on_done = nullptr);

}  // namespace sceam::sim
