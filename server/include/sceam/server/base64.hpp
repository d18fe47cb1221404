#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace sceam::server {

// RFC 4648 base64 (standard alphabet, padding optional). Whitespace is skipped, and a
// leading data URL header ("data:image/png;base64,") is accepted, since browsers make
// those. Empty optional when the text is not base64.
std::optional<std::vector<std::uint8_t>> DecodeBase64(std::string_view text);

}  // namespace sceam::server
