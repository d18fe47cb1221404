#include "sceam/server/json_reader.hpp"

#include <algorithm>
#include <utility>

#include "sceam/server/api_error.hpp"

namespace sceam::server {
namespace {

// Bracket depth outside strings; linear and allocation-free, run before the parser.
std::size_t NestingDepth(std::string_view text) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

const char* TypeName(const nlohmann::json& value) {
  if (value.is_number_integer()) return "an integer";
  if (value.is_number()) return "a number";
  return value.type_name();
}

}  // namespace

nlohmann::json ParseJsonBody(std::string_view body, const std::string& field,
                             std::size_t max_depth) {
  if (body.empty()) throw ApiError::BadRequest(field, "the body is empty; JSON expected");
  if (NestingDepth(body) > max_depth) {
    throw ApiError::BadRequest(field,
                               "JSON nested deeper than " + std::to_string(max_depth) + " levels");
  }
  try {
    return nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& error) {
    throw ApiError::BadRequest(field, std::string("malformed JSON: ") + error.what());
  } catch (const nlohmann::json::out_of_range& error) {
    // A number beyond double's range (1e400) is well-formed JSON that we cannot hold.
    throw ApiError::BadRequest(field, std::string("unreadable JSON: ") + error.what());
  }
}

JsonReader::JsonReader(const nlohmann::json& value, std::string path)
    : value_(&value), path_(std::move(path)) {}

std::string JsonReader::ChildPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonReader::Fail(const std::string& expected) const {
  throw ApiError::BadRequest(path_.empty() ? "body" : path_,
                             "expected " + expected + ", got " + TypeName(*value_));
}

const JsonReader& JsonReader::ExpectObject() const {
  if (!value_->is_object()) Fail("an object");
  return *this;
}

const JsonReader& JsonReader::OnlyKeys(std::initializer_list<std::string_view> known) const {
  if (!value_->is_object()) Fail("an object");
  for (const auto& [key, unused] : value_->items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw ApiError::BadRequest(ChildPath(key), "unknown key");
    }
  }
  return *this;
}

bool JsonReader::Has(std::string_view key) const {
  return value_->is_object() && value_->contains(key) && !(*value_)[std::string(key)].is_null();
}

JsonReader JsonReader::Required(std::string_view key) const {
  if (!value_->is_object()) Fail("an object");
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) {
    throw ApiError::BadRequest(ChildPath(key), "required");
  }
  return {*it, ChildPath(key)};
}

std::optional<JsonReader> JsonReader::Optional(std::string_view key) const {
  if (!value_->is_object()) Fail("an object");
  auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) return std::nullopt;
  return JsonReader(*it, ChildPath(key));
}

std::size_t JsonReader::ArraySize() const {
  if (!value_->is_array()) Fail("an array");
  return value_->size();
}

JsonReader JsonReader::Element(std::size_t index) const {
  return {(*value_)[index], path_ + "[" + std::to_string(index) + "]"};
}

double JsonReader::Number() const {
  if (!value_->is_number()) Fail("a number");
  return value_->get<double>();
}

std::int64_t JsonReader::Integer() const {
  if (value_->is_number_unsigned()) {
    const auto value = value_->get<std::uint64_t>();
    if (value > static_cast<std::uint64_t>(INT64_MAX)) Fail("an integer below 2^63");
    return static_cast<std::int64_t>(value);
  }
  if (!value_->is_number_integer()) Fail("an integer");
  return value_->get<std::int64_t>();
}

std::uint64_t JsonReader::Unsigned() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer()) Fail("a non-negative integer");
  Fail("an integer");
}

bool JsonReader::Boolean() const {
  if (!value_->is_boolean()) Fail("a boolean");
  return value_->get<bool>();
}

std::string JsonReader::String() const {
  if (!value_->is_string()) Fail("a string");
  return value_->get<std::string>();
}

}  // namespace sceam::server
