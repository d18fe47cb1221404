#include "sim_arguments.hpp"

#include "session_settings.hpp"

namespace sceam::sim {

void AddSimArguments(CLI::App& command, SimArguments& arguments) {
  command.add_option("--beams", arguments.beams, "LIDAR beams over 360 degrees")
      ->check(CLI::Range(16, 4096));
  command.add_option("--rate", arguments.rate_hz, "LIDAR rate in Hz (one sim step per scan)")
      ->check(CLI::Range(1.0, 50.0));
  command.add_option("--max-time", arguments.max_sim_time_s, "Cap on simulated seconds per run")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--start", arguments.start, "Start pose x,y[,theta] (default: most open spot)")
      ->delimiter(',')
      ->expected(2, 3);
  command
      .add_option("--resolution", arguments.resolution,
                  "Metres per pixel of a bare image (PNG/PGM without YAML; grey >= 250 is free)")
      ->check(CLI::PositiveNumber);
  command
      .add_option("--retarget", arguments.retarget_period_s,
                  "Seconds between plans while driving (0: only on reached or failed)")
      ->check(CLI::NonNegativeNumber);
  command.add_flag("--no-drift", arguments.no_drift, "Perfect odometry");
  command.add_option("--config", arguments.config_file,
                     "Session config (JSON, the config of POST /v1/sessions): mapping, viewpoint "
                     "and strategy options over the simulator's defaults; --strategy still "
                     "chooses the strategy");
}

Result<ExperimentSettings> SettingsFrom(const SimArguments& arguments) {
  ExperimentSettings settings;
  settings.run.lidar.beams = arguments.beams;
  settings.run.lidar.rate_hz = arguments.rate_hz;
  settings.run.max_sim_time_s = arguments.max_sim_time_s;
  settings.run.retarget_period_s = arguments.retarget_period_s;
  if (arguments.start) {
    const std::vector<double>& start = *arguments.start;
    settings.run.start = Pose2{start[0], start[1], start.size() > 2 ? start[2] : 0.0};
  }
  if (arguments.no_drift) {
    settings.run.drive.drift.along_fraction = settings.run.drive.drift.across_fraction = 0.0;
    settings.run.drive.drift.heading_per_m_rad = settings.run.drive.drift.turn_fraction = 0.0;
  }
  if (!arguments.config_file.empty()) {
    if (const Result<Valid> applied = ApplySessionConfigFile(arguments.config_file, settings);
        !applied) {
      return applied.error();
    }
  }
  return settings;
}

}  // namespace sceam::sim
