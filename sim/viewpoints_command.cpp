#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "plan_files.hpp"
#include "sceam/exploration/viewpoint_detector.hpp"

namespace sceam::sim {
namespace {

struct ViewpointsArguments {
  std::string plan;
  std::optional<int> samples;
  std::optional<int> mesh;
  std::optional<std::string> kernel;
  std::optional<double> length_scale;
  std::uint64_t seed = 0;
  bool exact_depth = false;
  std::string preset = "default";
  std::optional<std::string> samples_file;
  std::optional<double> resolution;
  std::optional<std::string> prior_mean;
  std::optional<double> cell_size;
  std::optional<double> min_prominence;
  std::optional<double> min_depth;
  std::optional<double> noise;
  std::optional<double> coverage_radius;
};

[[noreturn]] void Fail(const std::string& message) {
  std::cerr << "sceam-sim viewpoints: " << message << "\n";
  throw CLI::RuntimeError(2);
}

ViewpointOptions OptionsFrom(const ViewpointsArguments& arguments) {
  ViewpointOptions options =
      arguments.preset == "method" ? ViewpointOptions::Method() : ViewpointOptions::Defaults();
  if (arguments.samples) {
    options.sampling.samples = *arguments.samples;
    options.sampling.samples_per_m2 = 0.0;
  }
  if (arguments.mesh) {
    options.mesh.size = *arguments.mesh;
    options.mesh.cell_size_m = 0.0;
  }
  if (arguments.kernel) {
    options.gp.kernel = *arguments.kernel == "rbf" ? KernelType::kRbf : KernelType::kMatern52;
  }
  if (arguments.length_scale) options.gp.length_scale_m = *arguments.length_scale;
  if (arguments.exact_depth) options.depth.method = DepthMethod::kExact;
  if (arguments.prior_mean) {
    options.gp.prior_mean = *arguments.prior_mean == "depth" ? PriorMean::kDepth : PriorMean::kZero;
  }
  if (arguments.cell_size) {
    options.mesh.cell_size_m = *arguments.cell_size;
  }
  if (arguments.min_prominence) options.peaks.min_prominence_m = *arguments.min_prominence;
  if (arguments.min_depth) options.peaks.min_depth_m = *arguments.min_depth;
  if (arguments.noise) options.gp.noise_variance = *arguments.noise;
  if (arguments.coverage_radius) options.peaks.coverage_radius_m = *arguments.coverage_radius;
  options.sampling.seed = arguments.seed;
  return options;
}

TrainingSet LoadTrainingSet(const std::string& path) {
  Result<std::string> text = ReadFile(path);
  if (!text) Fail(text.error().ToString());
  const nlohmann::json samples = nlohmann::json::parse(*text, nullptr, false);
  if (!samples.is_object() || !samples.contains("X") || !samples.contains("y") ||
      !samples["X"].is_array() || !samples["y"].is_array() ||
      samples["X"].size() != samples["y"].size()) {
    Fail(path + ": expected {\"X\": [[x, y], ...], \"y\": [depth, ...]} of equal lengths");
  }
  TrainingSet training;
  try {
    for (std::size_t i = 0; i < samples["X"].size(); ++i) {
      training.points.emplace_back(samples["X"][i].at(0).get<double>(),
                                   samples["X"][i].at(1).get<double>());
      training.depths.push_back(samples["y"][i].get<double>());
    }
  } catch (const nlohmann::json::exception& error) {
    Fail(path + ": " + error.what());
  }
  return training;
}

void RunViewpoints(const ViewpointsArguments& arguments) {
  Result<FloorPlan> plan = LoadFloorPlan(arguments.plan, arguments.resolution);
  if (!plan) Fail(arguments.plan + ": " + plan.error().ToString());
  const ViewpointOptions options = OptionsFrom(arguments);
  std::optional<TrainingSet> training;
  if (arguments.samples_file) training = LoadTrainingSet(*arguments.samples_file);

  using Clock = std::chrono::steady_clock;
  nlohmann::json timings = nlohmann::json::object();
  const Clock::time_point start = Clock::now();
  Clock::time_point stage_start = start;
  auto on_stage_done = [&](std::string_view stage) {
    const Clock::time_point now = Clock::now();
    timings[std::string(stage)] =
        std::chrono::duration<double, std::milli>(now - stage_start).count();
    stage_start = now;
  };
  const ViewpointResult result = DetectViewpoints(plan->regions, options, training, on_stage_done);
  timings["total"] = std::chrono::duration<double, std::milli>(Clock::now() - start).count();

  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Point2& viewpoint : result.viewpoints)
    viewpoints.push_back({viewpoint.x(), viewpoint.y()});
  const nlohmann::json output = {
      {"viewpoints", viewpoints},
      {"peak_values", result.peak_values},
      {"mesh", {{"width", result.mesh.grid.width}, {"height", result.mesh.grid.height}}},
      {"training_samples", result.training.points.size()},
      {"prepared",
       {{"area_m2", Area(result.prepared)}, {"vertices", VertexCount(result.prepared)}}},
      {"timings_ms", timings}};
  std::cout << output.dump() << "\n";
}

}  // namespace

void AddViewpointsCommand(CLI::App& app) {
  auto arguments = std::make_shared<ViewpointsArguments>();
  CLI::App* command = app.add_subcommand("viewpoints", "Viewpoints of a floor plan, as JSON");
  command
      ->add_option("--plan", arguments->plan,
                   "Floor plan: JSON, GeoJSON, HouseExpo, map YAML, PGM/PNG")
      ->required();
  command->add_option("--samples", arguments->samples, "Fixed number of GP training points")
      ->check(CLI::Range(3, 20000));
  command->add_option("--mesh", arguments->mesh, "Cells per side of the prediction mesh")
      ->check(CLI::Range(2, 4096));
  command->add_option("--kernel", arguments->kernel, "GP kernel")
      ->check(CLI::IsMember({"matern52", "rbf"}));
  command->add_option("--length-scale", arguments->length_scale, "GP length scale in metres")
      ->check(CLI::PositiveNumber);
  command->add_option("--seed", arguments->seed, "Seed of the training-point sampler");
  command->add_flag("--exact-depth", arguments->exact_depth,
                    "Exact point-to-segment depth instead of the kd-tree over boundary points");
  command->add_option("--preset", arguments->preset, "method: the reference's exact settings")
      ->check(CLI::IsMember({"default", "method"}));
  command->add_option("--samples-file", arguments->samples_file,
                      "Training points and depths as {\"X\": [...], \"y\": [...]}");
  command->add_option("--resolution", arguments->resolution, "Metres per pixel of a bare image")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--prior-mean", arguments->prior_mean, "GP prior mean: zero or the exact depth")
      ->check(CLI::IsMember({"zero", "depth"}));
  command
      ->add_option("--cell-size", arguments->cell_size,
                   "Mesh cell size in metres (instead of --mesh)")
      ->check(CLI::PositiveNumber);
  command->add_option("--min-prominence", arguments->min_prominence,
                      "Prominence rule: metres a peak must stand above its saddle");
  command->add_option("--min-depth", arguments->min_depth,
                      "Prominence rule: lowest peak depth in metres");
  command->add_option("--noise", arguments->noise, "GP noise variance")->check(CLI::PositiveNumber);
  command->add_option(
      "--coverage-radius", arguments->coverage_radius,
      "Prominence rule: add viewpoints where nothing is seen within this many metres");
  command->callback([arguments] { RunViewpoints(*arguments); });
}

}  // namespace sceam::sim
