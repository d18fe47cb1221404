#pragma once

// The simulation flags `run` and `bench` share, in one place: the robot's sensor and
// limits, the run's caps, and a session config for the mapping, viewpoint and strategy
// options. Everything else keeps core's defaults.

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
  std::string config_file;  // empty: the simulator's defaults
};

void AddSimArguments(CLI::App& command, SimArguments& arguments);

// The settings of every experiment the arguments describe (strategy and seed unset); an
// InputError when the config file is unreadable or has a bad key.
Result<ExperimentSettings> SettingsFrom(const SimArguments& arguments);

}  // namespace sceam::sim
