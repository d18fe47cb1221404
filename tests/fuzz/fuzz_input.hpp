#pragma once

// What every target shares: the input as text, and the one kind of exception a decoder
// may throw (anything else would be a 500 from the daemon, and libFuzzer reports it).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "sceam/server/api_error.hpp"

namespace sceam::fuzz {

inline std::string_view Text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline std::span<const std::uint8_t> Bytes(const std::uint8_t* data, std::size_t size) {
  return {data, size};
}

// Runs `decode`, swallowing the ApiError that refuses bad input.
template <typename Decode>
void Refusable(Decode&& decode) {
  try {
    decode();
  } catch (const server::ApiError&) {
  }
}

}  // namespace sceam::fuzz
