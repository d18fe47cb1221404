#include "sceam/server/option_visitors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sceam::server {
namespace {

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

OptionsDecoder::OptionsDecoder(JsonReader object) : object_(std::move(object)) {}

std::optional<JsonReader> OptionsDecoder::Visit(std::string_view key, bool allow_null) {
  visited_.emplace_back(key);
  auto it = object_.json().find(key);
  if (it == object_.json().end()) return std::nullopt;
  if (it->is_null() && !allow_null) {
    throw ApiError::BadRequest(object_.ChildPath(key), "must not be null");
  }
  return JsonReader(*it, object_.ChildPath(key));
}

void OptionsDecoder::Number(std::string_view key, double& value, NumberRange range) {
  const auto field = Visit(key);
  if (!field) return;
  const double number = field->Number();
  if (!(number >= range.min && number <= range.max)) {
    throw ApiError::Unprocessable(field->path(), FormatNumber(number) + " is outside [" +
                                                     FormatNumber(range.min) + ", " +
                                                     FormatNumber(range.max) + "]");
  }
  value = number;
}

std::optional<std::int64_t> OptionsDecoder::IntegerIn(std::string_view key, IntRange range) {
  const auto field = Visit(key);
  if (!field) return std::nullopt;
  const std::int64_t number = field->Integer();
  if (number < range.min || number > range.max) {
    throw ApiError::Unprocessable(field->path(), std::to_string(number) + " is outside [" +
                                                     std::to_string(range.min) + ", " +
                                                     std::to_string(range.max) + "]");
  }
  return number;
}

void OptionsDecoder::Integer(std::string_view key, int& value, IntRange range) {
  if (const auto number = IntegerIn(key, range)) value = static_cast<int>(*number);
}

void OptionsDecoder::Count(std::string_view key, std::size_t& value, IntRange range) {
  if (const auto number = IntegerIn(key, range)) value = static_cast<std::size_t>(*number);
}

void OptionsDecoder::Limit(std::string_view key, double& value, NumberRange range) {
  const auto field = Visit(key, true);
  if (!field) return;
  if (field->IsNull()) {
    value = std::numeric_limits<double>::infinity();
    return;
  }
  const double number = field->Number();
  if (!(number >= range.min && number <= range.max)) {
    throw ApiError::Unprocessable(
        field->path(), FormatNumber(number) + " is outside [" + FormatNumber(range.min) + ", " +
                           FormatNumber(range.max) + "] (null: no limit)");
  }
  value = number;
}

void OptionsDecoder::Box(std::string_view key, std::optional<BoundingBox>& value, double max_abs) {
  const auto field = Visit(key, true);
  if (!field) return;
  if (field->IsNull()) {
    value.reset();
    return;
  }
  field->OnlyKeys({"min", "max"});
  auto corner = [&](const char* name) {
    const JsonReader point = field->Required(name);
    if (point.ArraySize() != 2) throw ApiError::BadRequest(point.path(), "expected [x, y]");
    const Point2 p{point.Element(0).Number(), point.Element(1).Number()};
    if (p.cwiseAbs().maxCoeff() > max_abs) {
      throw ApiError::Unprocessable(point.path(),
                                    "farther than " + FormatNumber(max_abs) + " m from the origin");
    }
    return p;
  };
  BoundingBox box{corner("min"), corner("max")};
  if (!(box.max.x() > box.min.x() && box.max.y() > box.min.y())) {
    throw ApiError::Unprocessable(field->ChildPath("max"), "must lie above and right of min");
  }
  value = box;
}

void OptionsDecoder::Seed(std::string_view key, std::uint64_t& value) {
  const auto field = Visit(key);
  if (field) value = field->Unsigned();
}

void OptionsDecoder::Boolean(std::string_view key, bool& value) {
  const auto field = Visit(key);
  if (field) value = field->Boolean();
}

void OptionsDecoder::Finish() const {
  for (const auto& [key, unused] : object_.json().items()) {
    if (std::find(visited_.begin(), visited_.end(), key) == visited_.end()) {
      throw ApiError::BadRequest(object_.ChildPath(key), "unknown key");
    }
  }
}

}  // namespace sceam::server
