#include "sceam/server/route_table.hpp"

#include <chrono>

#include "sceam/server/api_error.hpp"

namespace sceam::server {
namespace {

constexpr const char* kUnmatched = "unmatched";

std::string PatternRegex(const std::string& pattern) {
  static const std::regex kPlaceholder(R"(\{[a-z_]+\})");
  return std::regex_replace(pattern, kPlaceholder, "([A-Za-z0-9_-]{1,64})");
}

const char* StatusTitle(int status) {
  switch (status) {
    case 400:
      return "Bad request";
    case 413:
      return "Content too large";
    case 414:
      return "URI too long";
    case 416:
      return "Range not satisfiable";
    default:
      return "HTTP error";
  }
}

void WriteProblem(httplib::Response& response, const ApiError& error, const std::string& path) {
  response.status = error.status();
  response.body = error.ToJson(path).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  response.headers.erase("Content-Type");
  response.set_header("Content-Type", "application/problem+json");
  if (error.status() == 401) response.set_header("WWW-Authenticate", "Bearer realm=\"sceamd\"");
}

}  // namespace

RouteTable::RouteTable(Metrics& metrics, const BearerAuth& auth, const EventLog& log,
                       std::size_t max_body_bytes)
    : metrics_(metrics), auth_(auth), log_(log), max_body_bytes_(max_body_bytes) {}

void RouteTable::Add(std::string method, std::string pattern, Access access, RouteHandler handler) {
  std::string source = PatternRegex(pattern);
  std::regex regex(source);
  routes_.push_back({std::move(method), std::move(pattern), std::move(source), std::move(regex),
                     access, std::move(handler)});
}

void RouteTable::Install(httplib::Server& server) const {
  for (const Route& route : routes_) {
    const std::string& regex = route.regex_source;
    auto plain = [this, &route](const httplib::Request& request, httplib::Response& response) {
      Dispatch(route, request, response, nullptr);
    };
    auto with_body = [this, &route](const httplib::Request& request, httplib::Response& response,
                                    const httplib::ContentReader& reader) {
      Dispatch(route, request, response, &reader);
    };
    if (route.method == "GET") server.Get(regex, plain);
    if (route.method == "POST") server.Post(regex, with_body);
    if (route.method == "PUT") server.Put(regex, with_body);
    if (route.method == "DELETE") server.Delete(regex, with_body);
  }
  // Bodies sent to unknown routes are read within the limit too (httplib would read a
  // chunked one unbounded), then answered 404 or 405.
  auto unmatched = [this](const httplib::Request& request, httplib::Response& response,
                          const httplib::ContentReader& reader) {
    const auto start = std::chrono::steady_clock::now();
    RequestContext context(request, response, &reader, max_body_bytes_);
    context.Drain();
    Unmatched(request, response);
    Respond(request.method, kUnmatched, request, response,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  server.Post(".*", unmatched);
  server.Put(".*", unmatched);
  server.Patch(".*", unmatched);
  server.Delete(".*", unmatched);
  // Called for every response of status >= 400: only those without a body are ours to
  // fill (unknown GET routes, and httplib's own 400/414 for malformed requests).
  server.set_error_handler(httplib::Server::HandlerWithResponse(
      [this](const httplib::Request& request, httplib::Response& response) {
        if (!response.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        if (response.status == 404) {
          Unmatched(request, response);
        } else {
          WriteProblem(response,
                       ApiError(response.status, "http-error", StatusTitle(response.status),
                                "the request could not be handled"),
                       request.path);
        }
        Respond(request.method, kUnmatched, request, response, 0.0);
        return httplib::Server::HandlerResponse::Handled;
      }));
}

void RouteTable::Unmatched(const httplib::Request& request, httplib::Response& response) const {
  std::string allow;
  for (const Route& route : routes_) {
    if (std::regex_match(request.path, route.regex)) {
      allow += (allow.empty() ? "" : ", ") + route.method;
    }
  }
  if (allow.empty()) {
    WriteProblem(response, ApiError::NotFound("no route " + request.path), request.path);
    return;
  }
  WriteProblem(response,
               ApiError::MethodNotAllowed(request.method + " is not allowed on " + request.path +
                                          " (allowed: " + allow + ")"),
               request.path);
  response.set_header("Allow", allow);
}

void RouteTable::Dispatch(const Route& route, const httplib::Request& request,
                          httplib::Response& response, const httplib::ContentReader* reader) const {
  const auto start = std::chrono::steady_clock::now();
  RequestContext context(request, response, reader, max_body_bytes_);
  try {
    if (auth_.Required(route.access == Access::kWrite) &&
        !auth_.Accepts(request.get_header_value("Authorization"))) {
      context.Drain();
      throw ApiError::Unauthorized("this route needs Authorization: Bearer <token>");
    }
    route.handler(context);
    context.Drain();
  } catch (const ApiError& error) {
    context.Drain();
    WriteProblem(response, error, request.path);
  } catch (const std::exception& error) {
    context.Drain();
    log_.Error("request failed",
               {{"method", request.method}, {"path", request.path}, {"error", error.what()}});
    WriteProblem(response,
                 ApiError(500, "internal", "Internal server error",
                          "the daemon failed to handle this request; it is logged"),
                 request.path);
  }
  Respond(route.method, route.pattern, request, response,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void RouteTable::Respond(const std::string& method, const std::string& label,
                         const httplib::Request& request, const httplib::Response& response,
                         double seconds) const {
  metrics_.ObserveRequest(method, label, response.status, seconds);
  log_.Write(response.status >= 500 ? spdlog::level::err : spdlog::level::info, "request",
             {{"method", method},
              {"path", request.path},
              {"route", label},
              {"status", response.status},
              {"ms", seconds * 1e3},
              {"remote", request.remote_addr}});
}

}  // namespace sceam::server
