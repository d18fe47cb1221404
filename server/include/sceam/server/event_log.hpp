#pragma once

#include <memory>
#include <string_view>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

namespace sceam::server {

// The daemon's log: an event message with structured fields, written as text
// ("message key=value ...") or as one JSON object per line ({"time", "level", "msg",
// fields...}) for log collectors.
class EventLog {
 public:
  enum class Format { kText, kJson };

  // Sets the logger's pattern for the format; the logger's sinks decide where lines go.
  EventLog(std::shared_ptr<spdlog::logger> logger, Format format);

  void Write(spdlog::level::level_enum level, std::string_view message,
             const nlohmann::json& fields = nlohmann::json::object()) const;
  void Info(std::string_view message,
            const nlohmann::json& fields = nlohmann::json::object()) const {
    Write(spdlog::level::info, message, fields);
  }
  void Warn(std::string_view message,
            const nlohmann::json& fields = nlohmann::json::object()) const {
    Write(spdlog::level::warn, message, fields);
  }
  void Error(std::string_view message,
             const nlohmann::json& fields = nlohmann::json::object()) const {
    Write(spdlog::level::err, message, fields);
  }

 private:
  std::shared_ptr<spdlog::logger> logger_;
  Format format_;
};

}  // namespace sceam::server
