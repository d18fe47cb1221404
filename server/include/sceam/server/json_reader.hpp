#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sceam::server {

// Parses a request body. Malformed JSON, or nesting deeper than max_depth (a bound that
// keeps a hostile body from exhausting the stack), is a 400 naming `field`.
nlohmann::json ParseJsonBody(std::string_view body, const std::string& field = "body",
                             std::size_t max_depth = 64);

// Typed, read-only access to one JSON value that knows where it sits in the request
// ("config.gp.length_scale_m", "scans[3].ranges[7]"), so that every error names the field.
// Wrong types and missing keys throw ApiError 400; non-finite numbers cannot occur in JSON.
class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string path);

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  std::string ChildPath(std::string_view key) const;
  bool IsNull() const { return value_->is_null(); }

  // Objects. `ExpectObject` throws unless this is an object; `OnlyKeys` throws 400 on the
  // first key not in `known`.
  const JsonReader& ExpectObject() const;
  const JsonReader& OnlyKeys(std::initializer_list<std::string_view> known) const;
  bool Has(std::string_view key) const;
  JsonReader Required(std::string_view key) const;
  std::optional<JsonReader> Optional(std::string_view key) const;  // absent or null: none

  // Arrays.
  std::size_t ArraySize() const;  // throws unless an array
  JsonReader Element(std::size_t index) const;

  double Number() const;
  std::int64_t Integer() const;
  std::uint64_t Unsigned() const;
  bool Boolean() const;
  std::string String() const;

 private:
  [[noreturn]] void Fail(const std::string& expected) const;

  const nlohmann::json* value_;
  std::string path_;
};

}  // namespace sceam::server
