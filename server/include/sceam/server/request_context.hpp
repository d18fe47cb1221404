#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include "sceam/server/httplib.hpp"

#include "sceam/server/request_body.hpp"

namespace sceam::server {

// What a route handler sees of its request: path parameters, checked query parameters,
// and the body, read on first use within the daemon's size limit (which httplib 0.11
// enforces for Content-Length bodies but not for chunked ones; this reader enforces it
// for both).
class RequestContext {
 public:
  RequestContext(const httplib::Request& request, httplib::Response& response,
                 const httplib::ContentReader* reader, std::size_t max_body_bytes);

  const httplib::Request& request() const { return request_; }
  httplib::Response& response() { return response_; }

  // The n-th capture of the route's pattern (1-based).
  std::string PathParam(std::size_t index) const;
  // A query parameter restricted to `allowed`; 400 naming it otherwise.
  std::string QueryChoice(const std::string& name, std::initializer_list<std::string_view> allowed,
                          std::string_view fallback) const;

  // 413 when too large, 400 when the connection broke off.
  const RequestBody& Body();
  // The body as JSON: 415 unless its media type is JSON (application/json or +json);
  // an empty body is allowed only when `optional`, and then yields "".
  const std::string& JsonText(bool optional = false);
  // Reads whatever the handler left unread, so that a keep-alive connection stays in
  // step; errors are swallowed (the response is decided already).
  void Drain();

  // Conditional GET: sets ETag to `tag` and answers 304 (returning true) when the client's
  // If-None-Match already names it.
  bool NotModified(const std::string& tag);

  void Json(int status, const nlohmann::json& body);
  void Send(int status, std::string body, const std::string& content_type);

 private:
  const httplib::Request& request_;
  httplib::Response& response_;
  const httplib::ContentReader* reader_;
  std::size_t max_body_bytes_;
  bool read_ = false;
  RequestBody body_;
};

// "application/json; charset=utf-8" -> "application/json".
std::string MediaType(const std::string& content_type_header);

}  // namespace sceam::server
