#include <iostream>
#include <memory>

#include "commands.hpp"
#include "experiment_inputs.hpp"
#include "metrics_json.hpp"
#include "run_outputs.hpp"
#include "sim_arguments.hpp"

namespace sceam::sim {
namespace {

struct RunArguments {
  std::string plan;
  std::string strategy = "sceam";
  std::uint64_t seed = 1;
  std::string out;
  SimArguments sim;
};

[[noreturn]] void Fail(const std::string& message) {
  std::cerr << "sceam-sim run: " << message << "\n";
  throw CLI::RuntimeError(2);
}

void RunRun(const RunArguments& arguments) {
  const Result<StrategyPreset> strategy = ParseStrategyPreset(arguments.strategy);
  if (!strategy) Fail(strategy.error().ToString());
  const Result<ExperimentPlan> plan = LoadExperimentPlan(arguments.plan, arguments.sim.resolution);
  if (!plan) Fail(arguments.plan + ": " + plan.error().ToString());
  ExperimentSettings settings = SettingsFrom(arguments.sim);
  settings.strategy = *strategy;
  settings.seed = arguments.seed;
  if (const Result<Valid> start = ValidateStart(*plan, settings); !start) {
    Fail(start.error().ToString());
  }
  const ExperimentResult result = RunExperiment(*plan, settings);
  if (!arguments.out.empty()) {
    const Result<Valid> written = WriteRunOutputs(arguments.out, *plan, result);
    if (!written) Fail(written.error().ToString());
  }
  nlohmann::json summary = ExperimentToJson(*plan, result);
  summary.erase("goals");
  summary.erase("decision_log");
  summary.erase("truth");
  summary["wall_clock"].erase("decision_ms");
  std::cout << summary.dump() << "\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto arguments = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "run", "Explore a floor plan with a simulated robot; metrics as JSON on stdout");
  command
      ->add_option("--plan", arguments->plan, "Floor plan: JSON, GeoJSON, HouseExpo, map YAML, PNG")
      ->required();
  command->add_option("--strategy", arguments->strategy,
                      "sceam, isceam, nearest_frontier, information_greedy, hybrid25/50/75");
  command->add_option("--seed", arguments->seed, "Seed of the sensor noise, drift and sampling");
  command->add_option("--out", arguments->out,
                      "Directory for metrics.json, trajectory.csv, map.pgm/yaml, polygons.geojson");
  AddSimArguments(*command, arguments->sim);
  command->callback([arguments] { RunRun(*arguments); });
}

}  // namespace sceam::sim
