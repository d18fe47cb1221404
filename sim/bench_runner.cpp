#include "bench_runner.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

namespace sceam::sim {

std::vector<ExperimentResult> RunBench(
    const std::vector<ExperimentPlan>& plans, const BenchSpec& spec,
    const std::function<void(const ExperimentResult&)>& on_done) {
  struct Job {
    const ExperimentPlan* plan;
    StrategyPreset strategy;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (const ExperimentPlan& plan : plans) {
    for (StrategyPreset strategy : spec.strategies) {
      for (int run = 0; run < spec.runs; ++run) {
        jobs.push_back({&plan, strategy, spec.first_seed + static_cast<std::uint64_t>(run)});
      }
    }
  }
  std::vector<ExperimentResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      ExperimentSettings settings = spec.settings;
      settings.strategy = jobs[i].strategy;
      settings.seed = jobs[i].seed;
      results[i] = RunExperiment(*jobs[i].plan, settings);
      if (on_done) on_done(results[i]);
    }
  };
  const int threads =
      std::clamp(spec.jobs, 1, static_cast<int>(std::max<std::size_t>(1, jobs.size())));
  {
    std::vector<std::jthread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(work);
    work();
  }  // the jthreads join here
  return results;
}

}  // namespace sceam::sim
