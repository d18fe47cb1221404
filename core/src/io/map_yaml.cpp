#include "sceam/io/map_yaml.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sceam {
namespace {

constexpr std::string_view kSpaces = " \t\r";
constexpr std::array<std::string_view, 7> kKnownKeys = {
    "image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};

std::string_view Trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(kSpaces);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kSpaces) - first + 1);
}

// YAML starts a comment at `#` only at the line start or after whitespace, and never
// inside quotes, so `image: "my#map.pgm"` keeps its name.
std::string_view WithoutComment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string_view Unquoted(std::string_view value) {
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
      value.back() == value.front()) {
    return value.substr(1, value.size() - 2);
  }
  return value;
}

std::optional<double> ParseNumber(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

InputError KeyError(std::string_view key, std::string_view value, std::string_view why) {
  // Appending (rather than "'" + ...) avoids a false -Wrestrict from GCC 12's operator+.
  std::string message = "'";
  message.append(value).append("' ").append(why);
  return InputError{std::string(key), std::move(message)};
}

// `[x, y, yaw]` with three finite numbers.
std::optional<InputError> ParseOrigin(std::string_view value, MapMetadata& map) {
  constexpr std::string_view kExpected = "is not a list [x, y, yaw] of three finite numbers";
  if (value.size() < 2 || value.front() != '[' || value.back() != ']') {
    return KeyError("origin", value, kExpected);
  }
  std::vector<double> numbers;
  std::string_view rest = value.substr(1, value.size() - 2);
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::optional<double> number = ParseNumber(rest.substr(0, comma));
    if (!number || !std::isfinite(*number)) return KeyError("origin", value, kExpected);
    numbers.push_back(*number);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (numbers.size() != 3) return KeyError("origin", value, kExpected);
  map.origin_x_m = numbers[0];
  map.origin_y_m = numbers[1];
  map.origin_yaw_rad = numbers[2];
  return std::nullopt;
}

std::optional<InputError> ParseThreshold(std::string_view key, std::string_view value,
                                         double& threshold) {
  const std::optional<double> number = ParseNumber(value);
  if (!number || !(*number >= 0.0 && *number <= 1.0)) {
    return KeyError(key, value, "is not a number in [0, 1]");
  }
  threshold = *number;
  return std::nullopt;
}

std::optional<InputError> ParseValue(std::string_view key, std::string_view value,
                                     MapMetadata& map) {
  if (key == "image") {
    map.image = std::string(Unquoted(value));
    if (map.image.empty()) return KeyError(key, value, "is not an image name");
  } else if (key == "resolution") {
    const std::optional<double> number = ParseNumber(Unquoted(value));
    if (!number || !std::isfinite(*number) || *number <= 0.0) {
      return KeyError(key, value, "is not a positive finite number of metres per cell");
    }
    map.resolution_m = *number;
  } else if (key == "origin") {
    return ParseOrigin(value, map);
  } else if (key == "negate") {
    const std::string_view flag = Unquoted(value);
    if (flag != "0" && flag != "1") return KeyError(key, value, "is neither 0 nor 1");
    map.negate = flag == "1";
  } else if (key == "occupied_thresh") {
    return ParseThreshold(key, Unquoted(value), map.occupied_thresh);
  } else if (key == "free_thresh") {
    return ParseThreshold(key, Unquoted(value), map.free_thresh);
  } else if (key == "mode") {
    const std::string_view mode = Unquoted(value);
    if (mode == "trinary") {
      map.mode = MapMetadata::Mode::kTrinary;
    } else if (mode == "scale") {
      map.mode = MapMetadata::Mode::kScale;
    } else if (mode == "raw") {
      map.mode = MapMetadata::Mode::kRaw;
    } else {
      return KeyError(key, value, "is not one of trinary, scale, raw");
    }
  }
  return std::nullopt;
}

}  // namespace

Result<MapMetadata> ParseMapYaml(std::string_view text) {
  MapMetadata map;
  std::set<std::string, std::less<>> seen;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    const std::string_view raw_line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    const std::string_view line = Trim(WithoutComment(raw_line));
    if (line.empty() || line == "---" || line == "...") continue;
    // Indented lines belong to the value of the key above: only unknown keys have those.
    if (raw_line.front() == ' ' || raw_line.front() == '\t') continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      return InputError{"yaml", "line " + std::to_string(line_number) + " '" + std::string(line) +
                                    "' is not a 'key: value' pair"};
    }
    const std::string_view key = Unquoted(Trim(line.substr(0, colon)));
    const std::string_view value = Trim(line.substr(colon + 1));
    if (std::ranges::find(kKnownKeys, key) == kKnownKeys.end()) continue;
    if (!seen.emplace(key).second) {
      return InputError{std::string(key),
                        "is given twice (line " + std::to_string(line_number) + ")"};
    }
    if (std::optional<InputError> error = ParseValue(key, value, map)) return *error;
  }
  for (std::string_view required : {"image", "resolution", "origin"}) {
    if (!seen.contains(required)) return InputError{std::string(required), "is missing"};
  }
  if (map.free_thresh >= map.occupied_thresh) {
    return InputError{"free_thresh", "must be below occupied_thresh (" +
                                         std::to_string(map.free_thresh) +
                                         " >= " + std::to_string(map.occupied_thresh) + ")"};
  }
  return map;
}

}  // namespace sceam
