#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sceam/common/result.hpp"

namespace sceam::server {

// A request the service refuses, as RFC 9457 problem details: `status` is the HTTP code,
// `slug` the last part of the `type` URI, `field` the offending part of the request
// ("config.viewpoints.gp.length_scale_m", "scans[3].ranges") or empty. Route handlers
// throw it; the HTTP layer turns it into an `application/problem+json` response.
class ApiError : public std::runtime_error {
 public:
  ApiError(int status, std::string slug, std::string title, std::string detail,
           std::string field = {});

  // 400: the request cannot be read (syntax, types, missing or unknown keys).
  static ApiError BadRequest(std::string field, std::string detail);
  // 422: well-formed, but a value breaks a rule (range, geometry, ordering within a batch).
  static ApiError Unprocessable(std::string field, std::string detail);
  // 422 from core's own validation.
  static ApiError FromInputError(const InputError& error, const std::string& field_prefix = {});
  static ApiError NotFound(std::string detail);
  static ApiError Conflict(std::string slug, std::string detail, std::string field = {});
  static ApiError PayloadTooLarge(std::string detail);
  static ApiError UnsupportedMediaType(std::string detail);
  static ApiError Unauthorized(std::string detail);
  static ApiError MethodNotAllowed(std::string detail);
  static ApiError Unavailable(std::string detail);

  int status() const { return status_; }
  const std::string& slug() const { return slug_; }
  const std::string& title() const { return title_; }
  const std::string& detail() const { return detail_; }
  const std::string& field() const { return field_; }

  // The problem document; `instance` is the request path.
  nlohmann::json ToJson(const std::string& instance) const;

 private:
  int status_;
  std::string slug_;
  std::string title_;
  std::string detail_;
  std::string field_;
};

inline constexpr const char* kProblemTypePrefix = "urn:sceam:problem:";

}  // namespace sceam::server
