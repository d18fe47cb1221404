#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

#include "bench_charts.hpp"
#include "bench_runner.hpp"
#include "bench_summary.hpp"
#include "commands.hpp"
#include "experiment_inputs.hpp"
#include "metrics_json.hpp"
#include "progress_bar.hpp"
#include "run_outputs.hpp"
#include "sim_arguments.hpp"

namespace sceam::sim {
namespace {

struct BenchArguments {
  std::vector<std::string> plans;
  std::vector<std::string> strategies = {
      "sceam",    "isceam",   "nearest_frontier", "information_greedy",
      "hybrid25", "hybrid50", "hybrid75"};
  int runs = 10;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string out;
  int houses = 0;
  int house_rooms = 10;
  std::uint64_t house_seed = 0;
  SimArguments sim;
};

[[noreturn]] void Fail(const std::string& message) {
  std::cerr << "sceam-sim bench: " << message << "\n";
  throw CLI::RuntimeError(2);
}

std::vector<ExperimentPlan> LoadPlans(const BenchArguments& arguments) {
  std::vector<ExperimentPlan> plans;
  for (const std::string& path : ExpandPlanPaths(arguments.plans)) {
    Result<ExperimentPlan> plan = LoadExperimentPlan(path, arguments.sim.resolution);
    if (!plan) Fail(path + ": " + plan.error().ToString());
    plans.push_back(std::move(plan).value());
  }
  for (int k = 0; k < arguments.houses; ++k) {
    HouseOptions house;
    house.rooms = arguments.house_rooms;
    house.seed = arguments.house_seed + static_cast<std::uint64_t>(k);
    plans.push_back(GeneratedExperimentPlan(house));
  }
  if (plans.empty()) Fail("no plans: give --plans or --houses");
  return plans;
}

void WriteOutputs(const std::string& out, const std::string& markdown,
                  const std::vector<ExperimentResult>& results,
                  const std::vector<ExperimentPlan>& plans,
                  const std::vector<StrategyPreset>& strategies) {
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) Fail(out + ": cannot be created: " + error.message());
  std::ostringstream lines;
  for (const ExperimentResult& result : results) {
    const auto plan = std::find_if(plans.begin(), plans.end(),
                                   [&](const ExperimentPlan& p) { return p.name == result.plan; });
    nlohmann::json run = ExperimentToJson(*plan, result);
    run["wall_clock"].erase("decision_ms");
    run.erase("decision_log");
    lines << run.dump() << "\n";
  }
  const std::pair<std::string, std::string> files[] = {
      {"summary.md", markdown},
      {"summary.csv", BenchSummaryCsv(results, strategies)},
      {"by_plan.md", BenchByPlanMarkdown(results, strategies)},
      {"runs.csv", BenchRunsCsv(results)},
      {"runs.jsonl", lines.str()},
  };
  for (const auto& [name, text] : files) {
    const Result<Valid> written = WriteTextFile((std::filesystem::path(out) / name).string(), text);
    if (!written) Fail(written.error().ToString());
  }
  if (const Result<Valid> charts = WriteBenchCharts(out, results, strategies); !charts) {
    Fail(charts.error().ToString());
  }
}

void RunBenchCommand(const BenchArguments& arguments) {
  BenchSpec spec;
  for (const std::string& name : arguments.strategies) {
    const Result<StrategyPreset> strategy = ParseStrategyPreset(name);
    if (!strategy) Fail(strategy.error().ToString());
    spec.strategies.push_back(*strategy);
  }
  const std::vector<ExperimentPlan> plans = LoadPlans(arguments);
  spec.runs = arguments.runs;
  spec.jobs = arguments.jobs;
  spec.first_seed = arguments.seed;
  Result<ExperimentSettings> settings = SettingsFrom(arguments.sim);
  if (!settings) Fail(settings.error().ToString());
  spec.settings = std::move(*settings);
  for (const ExperimentPlan& plan : plans) {
    if (const Result<Valid> start = ValidateStart(plan, spec.settings); !start) {
      Fail(start.error().ToString());
    }
  }
  const int total = static_cast<int>(plans.size() * spec.strategies.size()) * spec.runs;
  ProgressBar progress(total, std::cerr);
  const std::vector<ExperimentResult> results =
      RunBench(plans, spec, [&](const ExperimentResult& result) {
        progress.Advance(result.plan + " " + std::string(ToString(result.strategy)) + " seed " +
                         std::to_string(result.seed));
      });
  progress.Finish();
  const std::string markdown = BenchMarkdown(results, spec.strategies);
  if (!arguments.out.empty())
    WriteOutputs(arguments.out, markdown, results, plans, spec.strategies);
  std::cout << markdown;
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto arguments = std::make_shared<BenchArguments>();
  CLI::App* command = app.add_subcommand(
      "bench", "Every strategy on every plan, several seeds: Markdown and CSV tables");
  command->add_option("--plans", arguments->plans, "Plan files or directories of plans");
  command->add_option("--strategies", arguments->strategies, "Comma-separated strategy names")
      ->delimiter(',');
  command->add_option("--runs", arguments->runs, "Seeds per plan and strategy")
      ->check(CLI::Range(1, 1000));
  command->add_option("--jobs", arguments->jobs, "Parallel runs")->check(CLI::Range(1, 64));
  command->add_option("--seed", arguments->seed, "Seed of the first run");
  command->add_option(
      "--out", arguments->out,
      "Directory for summary.md, summary.csv, by_plan.md, runs.csv, runs.jsonl, charts/*.png");
  command->add_option("--houses", arguments->houses, "Also this many generated houses")
      ->check(CLI::Range(0, 1000));
  command->add_option("--house-rooms", arguments->house_rooms, "Rooms of each generated house")
      ->check(CLI::Range(1, 60));
  command->add_option("--house-seed", arguments->house_seed, "Seed of the first generated house");
  AddSimArguments(*command, arguments->sim);
  command->callback([arguments] { RunBenchCommand(*arguments); });
}

}  // namespace sceam::sim
