#include "sceam/server/request_context.hpp"

#include <algorithm>
#include <cctype>

#include "sceam/server/api_error.hpp"

namespace sceam::server {

std::string MediaType(const std::string& header) {
  std::string type = header.substr(0, header.find(';'));
  type.erase(
      std::remove_if(type.begin(), type.end(), [](unsigned char c) { return std::isspace(c); }),
      type.end());
  std::transform(type.begin(), type.end(), type.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return type;
}

RequestContext::RequestContext(const httplib::Request& request, httplib::Response& response,
                               const httplib::ContentReader* reader, std::size_t max_body_bytes)
    : request_(request), response_(response), reader_(reader), max_body_bytes_(max_body_bytes) {}

std::string RequestContext::PathParam(std::size_t index) const {
  return index < request_.matches.size() ? std::string(request_.matches[index]) : std::string();
}

std::string RequestContext::QueryChoice(const std::string& name,
                                        std::initializer_list<std::string_view> allowed,
                                        std::string_view fallback) const {
  if (!request_.has_param(name)) return std::string(fallback);
  const std::string value = request_.get_param_value(name);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  std::string list;
  for (const std::string_view choice : allowed)
    list += (list.empty() ? "" : ", ") + std::string(choice);
  throw ApiError::BadRequest(name, "'" + value + "' is not one of: " + list);
}

const RequestBody& RequestContext::Body() {
  if (read_) return body_;
  read_ = true;
  body_.media_type = MediaType(request_.get_header_value("Content-Type"));
  // RFC 9112 6.3: a request with neither Content-Length nor chunked coding has no body
  // (httplib 0.11 would wait for the connection to close).
  const bool chunked =
      request_.get_header_value("Transfer-Encoding").find("chunked") != std::string::npos;
  const std::string length = request_.get_header_value("Content-Length");
  if (reader_ == nullptr || (!chunked && (length.empty() || length == "0"))) return body_;
  std::size_t total = 0;
  bool too_large = false;
  auto fits = [&](std::size_t length) {
    total += length;
    too_large = too_large || total > max_body_bytes_;
    return !too_large;
  };
  bool ok = false;
  if (request_.is_multipart_form_data()) {
    ok = (*reader_)(
        [&](const httplib::MultipartFormData& part) {
          body_.parts.push_back({part.name, part.filename, part.content_type, {}});
          return true;
        },
        [&](const char* data, std::size_t length) {
          if (!fits(length) || body_.parts.empty()) return false;
          body_.parts.back().content.append(data, length);
          return true;
        });
  } else {
    ok = (*reader_)([&](const char* data, std::size_t length) {
      if (!fits(length)) return false;
      body_.bytes.append(data, length);
      return true;
    });
  }
  if (!ok) {
    // The rest of the body is still in the socket: this connection cannot carry another
    // request.
    response_.set_header("Connection", "close");
    if (too_large || response_.status == 413) {
      throw ApiError::PayloadTooLarge("the body is larger than this daemon's limit of " +
                                      std::to_string(max_body_bytes_) + " bytes");
    }
    throw ApiError::BadRequest("body", "the request body could not be read");
  }
  return body_;
}

const std::string& RequestContext::JsonText(bool optional) {
  const RequestBody& body = Body();
  if (body.bytes.empty() && optional) return body.bytes;
  const std::string& type = body.media_type;
  if (type != "application/json" && !type.ends_with("+json")) {
    throw ApiError::UnsupportedMediaType("expected application/json, got '" + type + "'");
  }
  return body.bytes;
}

void RequestContext::Drain() {
  try {
    Body();
  } catch (const std::exception&) {
  }
}

bool RequestContext::NotModified(const std::string& tag) {
  const std::string quoted = "\"" + tag + "\"";
  response_.headers.erase("ETag");
  response_.set_header("ETag", quoted);
  const std::string wanted = request_.get_header_value("If-None-Match");
  if (wanted.empty() || (wanted != "*" && wanted.find(quoted) == std::string::npos)) return false;
  response_.status = 304;
  return true;
}

void RequestContext::Json(int status, const nlohmann::json& body) {
  Send(status, body.dump(), "application/json");
}

void RequestContext::Send(int status, std::string body, const std::string& content_type) {
  response_.status = status;
  response_.body = std::move(body);  // set_content would copy it
  response_.headers.erase("Content-Type");
  response_.set_header("Content-Type", content_type);
}

}  // namespace sceam::server
