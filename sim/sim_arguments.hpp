#pragma once

// The simulation flags `run` and `bench` share, in one place: the robot's sensor and
// limits and the run's caps. Everything else keeps core's defaults.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment.hpp"

namespace sceam::sim {

struct SimArguments {
  int beams = 720;
  double rate_hz = 10.0;
  double max_sim_time_s = 3600.0;
  double retarget_period_s = ExplorationRunOptions{}.retarget_period_s;
  std::optional<std::vector<double>> start;  // x, y[, theta]
  std::optional<double> resolution;          // metres per pixel of a bare image
  bool no_drift = false;
};

void AddSimArguments(CLI::App& command, SimArguments& arguments);

// The settings of every experiment the arguments describe (strategy and seed unset).
ExperimentSettings SettingsFrom(const SimArguments& arguments);

}  // namespace sceam::sim
