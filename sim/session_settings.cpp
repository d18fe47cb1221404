#include "session_settings.hpp"

#include "plan_files.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::sim {

server::SessionConfig SessionConfigOf(const ExperimentSettings& settings) {
  server::SessionConfig config;
  config.mapping = settings.mapper;
  config.exploration.strategy = settings.strategy;
  config.SetStrategy(settings.strategy_options);
  return config;
}

Result<Valid> ApplySessionConfig(const nlohmann::json& config, ExperimentSettings& settings) {
  server::SessionConfig decoded;
  try {
    const server::JsonReader reader(config, "config");
    decoded = server::DecodeSessionConfig(&reader, OccupancyGridOptions{}.max_cells,
                                          SessionConfigOf(settings));
  } catch (const server::ApiError& error) {
    return InputError{"--config", error.field() + ": " + error.detail()};
  }
  settings.mapper = decoded.mapping;
  settings.strategy_options = decoded.Strategy();
  return Valid{};
}

Result<Valid> ApplySessionConfigFile(const std::string& path, ExperimentSettings& settings) {
  const Result<std::string> text = ReadFile(path);
  if (!text) return InputError{"--config", text.error().ToString()};
  const nlohmann::json config = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (config.is_discarded()) return InputError{"--config", path + ": not JSON"};
  return ApplySessionConfig(config, settings);
}

}  // namespace sceam::sim
