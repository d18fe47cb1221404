#pragma once

// What session.cpp and session_decisions.cpp, the two halves of Session, both use.

#include <chrono>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

namespace sceam::server::session_support {

using Clock = std::chrono::steady_clock;

inline double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A journal entry's payload.
inline std::vector<std::uint8_t> Pack(const nlohmann::json& json) {
  return nlohmann::json::to_msgpack(json);
}

}  // namespace sceam::server::session_support
