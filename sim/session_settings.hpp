#pragma once

// An experiment's options as a session config (the `config` of POST /v1/sessions) and
// back: the REST client sends its options as one, and `--config` reads one onto the
// simulator's own defaults, so that a bench measures any option a session can set.

#include <nlohmann/json.hpp>
#include <string>

#include "experiment.hpp"
#include "sceam/common/result.hpp"
#include "sceam/server/session_config.hpp"

namespace sceam::sim {

server::SessionConfig SessionConfigOf(const ExperimentSettings& settings);

// Keys the config leaves out keep the settings' values; the strategy stays the settings'
// (the command line chooses it). An InputError on field "--config" names the bad key and
// leaves the settings as they were.
Result<Valid> ApplySessionConfig(const nlohmann::json& config, ExperimentSettings& settings);
// The same from a JSON file.
Result<Valid> ApplySessionConfigFile(const std::string& path, ExperimentSettings& settings);

}  // namespace sceam::sim
