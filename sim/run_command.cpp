#include <iostream>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "experiment_inputs.hpp"
#include "http_exploration_service.hpp"
#include "metrics_json.hpp"
#include "run_outputs.hpp"
#include "run_renders.hpp"
#include "sim_arguments.hpp"

namespace sceam::sim {
namespace {

struct RunArguments {
  std::string plan;
  std::string strategy = "sceam";
  std::uint64_t seed = 1;
  std::string out;
  std::string server;  // empty: in process
  std::string token;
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
  Result<ExperimentSettings> configured = SettingsFrom(arguments.sim);
  if (!configured) Fail(configured.error().ToString());
  ExperimentSettings settings = std::move(*configured);
  settings.strategy = *strategy;
  settings.seed = arguments.seed;
  if (!arguments.server.empty()) {
    settings.make_service =
        HttpServiceFactory(arguments.server, arguments.token,
                           "sceam-sim " + plan->name + " " + arguments.strategy + " seed " +
                               std::to_string(arguments.seed));
  }
  if (const Result<Valid> start = ValidateStart(*plan, settings); !start) {
    Fail(start.error().ToString());
  }
  const ExperimentResult result = RunExperiment(*plan, settings);
  if (!arguments.out.empty()) {
    const Result<Valid> written =
        WriteRunOutputs(arguments.out, *plan, result, settings.run.navigator.planning);
    if (!written) Fail(written.error().ToString());
    const Result<Valid> rendered = WriteRunRenders(arguments.out, result);
    if (!rendered) Fail(rendered.error().ToString());
  }
  nlohmann::json summary = ExperimentToJson(*plan, result);
  summary.erase("goals");
  summary.erase("decision_log");
  summary.erase("truth");
  summary["wall_clock"].erase("decision_ms");
  std::cout << summary.dump() << "\n";
  // Over REST a refused call is the daemon's or the network's failure, not the robot's.
  if (result.record.stop == StopReason::kServiceError) Fail(result.record.stop_message);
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
  command->add_option("--server", arguments->server,
                      "Explore through a live sceamd at this URL (http://127.0.0.1:8080) instead "
                      "of in process; same seed, same maps and goals");
  command->add_option("--token", arguments->token, "Bearer token of the daemon")
      ->envname("SCEAM_TOKEN");
  AddSimArguments(*command, arguments->sim);
  command->callback([arguments] { RunRun(*arguments); });
}

}  // namespace sceam::sim
