#include "sceam/server/api_error.hpp"

#include <utility>

namespace sceam::server {

ApiError::ApiError(int status, std::string slug, std::string title, std::string detail,
                   std::string field)
    : std::runtime_error(field.empty() ? detail : field + ": " + detail),
      status_(status),
      slug_(std::move(slug)),
      title_(std::move(title)),
      detail_(std::move(detail)),
      field_(std::move(field)) {}

ApiError ApiError::BadRequest(std::string field, std::string detail) {
  return {400, "invalid-request", "Bad request", std::move(detail), std::move(field)};
}

ApiError ApiError::Unprocessable(std::string field, std::string detail) {
  return {422, "invalid-value", "Unprocessable content", std::move(detail), std::move(field)};
}

ApiError ApiError::FromInputError(const InputError& error, const std::string& field_prefix) {
  std::string field = error.field;
  if (!field_prefix.empty()) {
    field = field.empty()          ? field_prefix
            : field.front() == '[' ? field_prefix + field
                                   : field_prefix + "." + field;
  }
  return Unprocessable(std::move(field), error.message);
}

ApiError ApiError::NotFound(std::string detail) {
  return {404, "not-found", "Not found", std::move(detail)};
}

ApiError ApiError::Conflict(std::string slug, std::string detail, std::string field) {
  return {409, std::move(slug), "Conflict", std::move(detail), std::move(field)};
}

ApiError ApiError::PayloadTooLarge(std::string detail) {
  return {413, "payload-too-large", "Content too large", std::move(detail)};
}

ApiError ApiError::UnsupportedMediaType(std::string detail) {
  return {415, "unsupported-media-type", "Unsupported media type", std::move(detail),
          "Content-Type"};
}

ApiError ApiError::Unauthorized(std::string detail) {
  return {401, "unauthorized", "Unauthorized", std::move(detail), "Authorization"};
}

ApiError ApiError::MethodNotAllowed(std::string detail) {
  return {405, "method-not-allowed", "Method not allowed", std::move(detail)};
}

ApiError ApiError::Unavailable(std::string detail) {
  return {503, "unavailable", "Service unavailable", std::move(detail)};
}

nlohmann::json ApiError::ToJson(const std::string& instance) const {
  nlohmann::json problem = {{"type", kProblemTypePrefix + slug_},
                            {"title", title_},
                            {"status", status_},
                            {"detail", detail_},
                            {"instance", instance}};
  if (!field_.empty()) problem["field"] = field_;
  return problem;
}

}  // namespace sceam::server
