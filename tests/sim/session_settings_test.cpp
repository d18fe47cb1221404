#include "session_settings.hpp"

#include <gtest/gtest.h>

#include "sceam/server/session_config.hpp"

namespace sceam::sim {
namespace {

TEST(SessionSettingsTest, AConfigSetsWhatItNamesAndKeepsTheSimulatorsDefaults) {
  ExperimentSettings settings;
  settings.strategy = StrategyPreset::kNearestFrontier;
  const ExperimentSettings defaults = settings;
  const nlohmann::json config = {{"mapping", {{"grid", {{"no_return_clear_m", 5.0}}}}},
                                 {"exploration", {{"strategy", "sceam"}}}};
  ASSERT_TRUE(ApplySessionConfig(config, settings));
  EXPECT_DOUBLE_EQ(settings.mapper.grid.no_return_clear_m, 5.0);
  // A session's config default buffers the viewpoints' polygon by 0.25 m (for a floor
  // plan); the simulator's (the scan polygons are already buffered) does not, and a config
  // that is silent on it keeps the simulator's.
  EXPECT_EQ(settings.strategy_options.viewpoints.prep.buffer_m,
            defaults.strategy_options.viewpoints.prep.buffer_m);
  EXPECT_NE(settings.strategy_options.viewpoints.prep.buffer_m,
            server::SessionConfig{}.viewpoints.prep.buffer_m);
  EXPECT_EQ(settings.strategy, StrategyPreset::kNearestFrontier);  // the command line's
}

TEST(SessionSettingsTest, ABadKeyIsNamedAndChangesNothing) {
  ExperimentSettings settings;
  for (const nlohmann::json& config :
       {nlohmann::json{{"mapping", {{"grid", {{"no_return_clear_m", -1.0}}}}}},
        nlohmann::json{{"mapping", {{"grid", {{"resolution_m", 0.1}, {"colour", 1}}}}}}}) {
    const Result<Valid> applied = ApplySessionConfig(config, settings);
    ASSERT_FALSE(applied);
    EXPECT_EQ(applied.error().field, "--config");
    EXPECT_NE(applied.error().message.find("config.mapping.grid."), std::string::npos)
        << applied.error().message;
    EXPECT_DOUBLE_EQ(settings.mapper.grid.no_return_clear_m, 0.0);
    EXPECT_DOUBLE_EQ(settings.mapper.grid.resolution_m, 0.05);
  }
  EXPECT_FALSE(ApplySessionConfig(nlohmann::json::array(), settings));
  EXPECT_FALSE(ApplySessionConfigFile("/no/such/config.json", settings));
}

}  // namespace
}  // namespace sceam::sim
