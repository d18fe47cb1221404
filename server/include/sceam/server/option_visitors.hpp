#pragma once

// The two visitors that walk an options struct's field list (option_fields.hpp): one
// reads a JSON object into the struct, checking types and ranges and refusing unknown
// keys; the other writes the struct back out. Because both walk the same list, a field's
// name, bounds and enum spellings are written once.

#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sceam/geometry/polygon.hpp"
#include "sceam/server/api_error.hpp"
#include "sceam/server/json_reader.hpp"

namespace sceam::server {

struct NumberRange {
  double min;
  double max;
};

struct IntRange {
  std::int64_t min;
  std::int64_t max;
};

template <typename Enum>
struct EnumName {
  std::string_view name;
  Enum value;
};

template <typename Enum>
struct Preset {
  std::string_view name;
  Enum (*make)();
};

// Reads the keys of one JSON object; keys it never visits are refused by Finish().
class OptionsDecoder {
 public:
  explicit OptionsDecoder(JsonReader object);

  void Number(std::string_view key, double& value, NumberRange range);
  void Integer(std::string_view key, int& value, IntRange range);
  void Count(std::string_view key, std::size_t& value, IntRange range);
  // null stands for +infinity ("no limit"), which JSON cannot spell.
  void Limit(std::string_view key, double& value, NumberRange range);
  void Seed(std::string_view key, std::uint64_t& value);
  void Boolean(std::string_view key, bool& value);
  // An optional axis-aligned box {min: [x, y], max: [x, y]}; null clears it.
  void Box(std::string_view key, std::optional<BoundingBox>& value, double max_abs);

  template <typename Enum, std::size_t N>
  void Choice(std::string_view key, Enum& value, const EnumName<Enum> (&names)[N]) {
    const auto field = Visit(key);
    if (!field) return;
    const std::string text = field->String();
    for (const auto& entry : names) {
      if (entry.name == text) {
        value = entry.value;
        return;
      }
    }
    std::string allowed;
    for (const auto& entry : names)
      allowed += (allowed.empty() ? "" : ", ") + std::string(entry.name);
    throw ApiError::Unprocessable(field->path(), "'" + text + "' is not one of: " + allowed);
  }

  // A named starting point ("defaults", "method") applied before the other keys.
  template <typename T, std::size_t N>
  void StartFrom(std::string_view key, T& value, const Preset<T> (&presets)[N]) {
    const auto field = Visit(key);
    if (!field) return;
    const std::string text = field->String();
    for (const auto& preset : presets) {
      if (preset.name == text) {
        value = preset.make();
        return;
      }
    }
    throw ApiError::Unprocessable(field->path(), "unknown preset '" + text + "'");
  }

  template <typename T>
  void Object(std::string_view key, T& value) {
    const auto field = Visit(key);
    if (!field) return;
    JsonReader object = *field;
    OptionsDecoder child(object.ExpectObject());
    VisitFields(child, value);
    child.Finish();
  }

  // Refuses the first key that no field claimed.
  void Finish() const;
  const std::string& path() const { return object_.path(); }

 private:
  std::optional<JsonReader> Visit(std::string_view key, bool allow_null = false);
  // The key's integer, refused outside the range; none when the key is absent.
  std::optional<std::int64_t> IntegerIn(std::string_view key, IntRange range);

  JsonReader object_;
  std::vector<std::string> visited_;
};

// Writes every field of a struct, presets excluded (the output is already explicit).
class OptionsEncoder {
 public:
  explicit OptionsEncoder(nlohmann::json& out) : out_(out) { out_ = nlohmann::json::object(); }

  void Number(std::string_view key, double& value, NumberRange) { out_[std::string(key)] = value; }
  void Integer(std::string_view key, int& value, IntRange) { out_[std::string(key)] = value; }
  void Count(std::string_view key, std::size_t& value, IntRange) { out_[std::string(key)] = value; }
  void Limit(std::string_view key, double& value, NumberRange) {
    out_[std::string(key)] = std::isinf(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
  }
  void Seed(std::string_view key, std::uint64_t& value) { out_[std::string(key)] = value; }
  void Boolean(std::string_view key, bool& value) { out_[std::string(key)] = value; }
  void Box(std::string_view key, std::optional<BoundingBox>& value, double) {
    out_[std::string(key)] = value ? nlohmann::json{{"min", {value->min.x(), value->min.y()}},
                                                    {"max", {value->max.x(), value->max.y()}}}
                                   : nlohmann::json(nullptr);
  }

  template <typename Enum, std::size_t N>
  void Choice(std::string_view key, Enum& value, const EnumName<Enum> (&names)[N]) {
    for (const auto& entry : names) {
      if (entry.value == value) out_[std::string(key)] = entry.name;
    }
  }

  template <typename T, std::size_t N>
  void StartFrom(std::string_view, T&, const Preset<T> (&)[N]) {}

  template <typename T>
  void Object(std::string_view key, T& value) {
    nlohmann::json& child_json = out_[std::string(key)];
    OptionsEncoder child(child_json);
    VisitFields(child, value);
  }

 private:
  nlohmann::json& out_;
};

// Decodes `reader` (an object) into `value`, starting from its current contents.
template <typename T>
void DecodeOptions(JsonReader reader, T& value) {
  OptionsDecoder decoder(reader.ExpectObject());
  VisitFields(decoder, value);
  decoder.Finish();
}

template <typename T>
nlohmann::json EncodeOptions(const T& value) {
  nlohmann::json out;
  T copy = value;
  OptionsEncoder encoder(out);
  VisitFields(encoder, copy);
  return out;
}

}  // namespace sceam::server
