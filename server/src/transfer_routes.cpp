// A session's event stream, and its export and import as JSON lines.

#include <chrono>
#include <memory>
#include <string>

#include "sceam/server/api_error.hpp"
#include "sceam/server/api_routes.hpp"
#include "sceam/server/response_codec.hpp"
#include "sceam/server/session_transfer.hpp"

namespace sceam::server {
namespace {

// How long a client waits before it retries a refused stream.
constexpr const char* kRetryAfterS = "5";

std::string FormatEvent(const SessionEvent& event) {
  return "id: " + std::to_string(event.id) + "\nevent: " + event.type + "\ndata: " + event.data +
         "\n\n";
}

std::uint64_t StartAfter(const RequestContext& context, Session& session) {
  const httplib::Request& request = context.request();
  std::string field = "Last-Event-ID";
  std::string text = request.get_header_value("Last-Event-ID");
  if (text.empty() && request.has_param("after")) {
    field = "after";
    text = request.get_param_value("after");
  }
  const std::uint64_t last = session.events().LastId();
  if (text.empty()) return last;
  if (text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw ApiError::BadRequest(field, "'" + text + "' is not an event id");
  }
  // An id from before a restart (ids start again at 1): everything still kept is new.
  const std::uint64_t after = std::stoull(text);
  return after > last ? 0 : after;
}

bool IsJsonLines(const std::string& media_type) {
  return media_type == "application/x-ndjson" || media_type == "application/jsonl" ||
         media_type == "application/json-lines";
}

}  // namespace

void AddTransferRoutes(RouteTable& routes, ApiServices& services) {
  SessionStore& store = services.store;

  routes.Add("GET", "/v1/sessions/{id}/events", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    struct Cursor {
      std::uint64_t after = 0;
      bool greeted = false;
    };
    auto cursor = std::make_shared<Cursor>();
    cursor->after = StartAfter(context, *session);
    EventStreams& streams = *services.streams;
    std::shared_ptr<void> slot = streams.TryOpen();
    if (!slot) {
      context.response().set_header("Retry-After", kRetryAfterS);
      throw ApiError::Unavailable("all " + std::to_string(streams.max_streams()) +
                                  " event streams are open; retry later");
    }
    const std::chrono::milliseconds heartbeat = services.stream_heartbeat;
    httplib::Response& response = context.response();
    response.set_header("Cache-Control", "no-cache");
    response.set_header("X-Accel-Buffering", "no");
    response.set_chunked_content_provider(
        "text/event-stream",
        [session, slot, cursor, &streams, heartbeat](std::size_t, httplib::DataSink& sink) {
          auto write = [&sink](const std::string& text) {
            return sink.write(text.data(), text.size());
          };
          if (!cursor->greeted) {
            // Tells the client it is subscribed: what it does from now on will be seen.
            cursor->greeted = true;
            return write("retry: 3000\nevent: hello\ndata: " +
                         nlohmann::json{{"session", session->info().id},
                                        {"revision", session->Revision()},
                                        {"last_event_id", cursor->after}}
                             .dump() +
                         "\n\n");
          }
          const SessionEvents::Batch batch = session->events().WaitAfter(cursor->after, heartbeat);
          if (streams.stopping()) {
            sink.done();
            return true;
          }
          for (const SessionEvent& event : batch.events) {
            if (!write(FormatEvent(event))) return false;
            cursor->after = event.id;
          }
          if (batch.closed) {
            write("event: closed\ndata: {\"reason\":\"the session was deleted\"}\n\n");
            sink.done();
            return true;
          }
          // A comment line: finds clients that went away, whose slot is then freed.
          return batch.events.empty() ? write(": keep-alive\n\n") : true;
        });
  });

  routes.Add("GET", "/v1/sessions/{id}/export", Access::kRead, [&](RequestContext& context) {
    const auto session = store.Find(context.PathParam(1));
    context.response().set_header(
        "Content-Disposition", "attachment; filename=\"" + session->info().id + ".sceam.jsonl\"");
    context.Send(200, ExportSession(*session), "application/x-ndjson");
  });

  routes.Add("POST", "/v1/sessions/import", Access::kWrite, [&](RequestContext& context) {
    const RequestBody& body = context.Body();
    if (!IsJsonLines(body.media_type)) {
      throw ApiError::UnsupportedMediaType(
          "expected application/x-ndjson (a session export), got '" + body.media_type + "'");
    }
    const auto session = ImportSession(store, body.bytes, services.max_grid_cells);
    context.response().set_header("Location", "/v1/sessions/" + session->info().id);
    context.Json(201, EncodeSessionDetail(session->Summary(), session->config()));
  });
}

}  // namespace sceam::server
