#pragma once

#include <CLI/CLI.hpp>

namespace sceam::sim {

// Each subcommand of sceam-sim lives in its own file and registers itself here.
// A command's callback throws CLI::RuntimeError(2) after printing a one-line error to
// stderr when its input is bad.
void AddViewpointsCommand(CLI::App& app);
void AddReplayCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddMakeHouseCommand(CLI::App& app);

}  // namespace sceam::sim
