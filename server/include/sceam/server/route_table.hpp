#pragma once

#include <cstddef>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "sceam/server/httplib.hpp"

#include "sceam/server/bearer_auth.hpp"
#include "sceam/server/event_log.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/request_context.hpp"

namespace sceam::server {

enum class Access { kRead, kWrite };

using RouteHandler = std::function<void(RequestContext&)>;

// The routes of the API and what every one of them shares: the bearer check, bounded
// body reading, problem+json for whatever a handler throws (an ApiError as itself,
// anything else as a logged 500), metrics and the access log. Unknown paths get 404,
// known paths with another method 405; both as problem+json.
class RouteTable {
 public:
  RouteTable(Metrics& metrics, const BearerAuth& auth, const EventLog& log,
             std::size_t max_body_bytes);

  // `pattern` is the route as documented ("/v1/sessions/{id}/scans"); each {name}
  // matches one path segment of [A-Za-z0-9_-]{1,64} and becomes a PathParam.
  void Add(std::string method, std::string pattern, Access access, RouteHandler handler);
  void Install(httplib::Server& server) const;

 private:
  struct Route {
    std::string method;
    std::string pattern;
    std::string regex_source;
    std::regex regex;
    Access access;
    RouteHandler handler;
  };

  void Dispatch(const Route& route, const httplib::Request& request, httplib::Response& response,
                const httplib::ContentReader* reader) const;
  // 404 or 405 with an Allow header.
  void Unmatched(const httplib::Request& request, httplib::Response& response) const;
  void Respond(const std::string& method, const std::string& label, const httplib::Request& request,
               const httplib::Response& response, double seconds) const;

  Metrics& metrics_;
  const BearerAuth& auth_;
  const EventLog& log_;
  std::size_t max_body_bytes_;
  std::vector<Route> routes_;
};

}  // namespace sceam::server
