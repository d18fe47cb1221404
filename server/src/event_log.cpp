#include "sceam/server/event_log.hpp"

#include <spdlog/pattern_formatter.h>

namespace sceam::server {

EventLog::EventLog(std::shared_ptr<spdlog::logger> logger, Format format)
    : logger_(std::move(logger)), format_(format) {
  const char* pattern = format_ == Format::kJson
                            ? R"({"time":"%Y-%m-%dT%H:%M:%S.%eZ","level":"%l",%v})"
                            : "%Y-%m-%dT%H:%M:%S.%eZ %^%l%$ %v";
  logger_->set_formatter(
      std::make_unique<spdlog::pattern_formatter>(pattern, spdlog::pattern_time_type::utc));
}

void EventLog::Write(spdlog::level::level_enum level, std::string_view message,
                     const nlohmann::json& fields) const {
  if (!logger_->should_log(level)) return;
  constexpr auto kReplace = nlohmann::json::error_handler_t::replace;
  std::string line;
  if (format_ == Format::kJson) {
    line = "\"msg\":" + nlohmann::json(message).dump(-1, ' ', false, kReplace);
    for (const auto& [key, value] : fields.items()) {
      line += ",\"" + key + "\":" + value.dump(-1, ' ', false, kReplace);
    }
  } else {
    line = std::string(message);
    for (const auto& [key, value] : fields.items()) {
      line += " " + key + "=" +
              (value.is_string() ? value.get<std::string>() : value.dump(-1, ' ', false, kReplace));
    }
  }
  logger_->log(level, "{}", line);
}

}  // namespace sceam::server
