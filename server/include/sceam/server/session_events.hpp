#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sceam::server {

// One server-sent event: `id` counts up per session from 1 (within one daemon's life),
// `data` is JSON text.
struct SessionEvent {
  std::uint64_t id = 0;
  std::string type;
  std::string data;
};

// What happened to a session, for GET .../events: new revisions, plans, goal results,
// `done`. The last `capacity` events are kept, so that a client reconnecting with
// Last-Event-ID misses nothing it could still be sent. Publishing never waits for a
// reader: a slow stream only falls behind.
class SessionEvents {
 public:
  explicit SessionEvents(std::size_t capacity = 512) : capacity_(capacity) {}

  void Publish(std::string type, const nlohmann::json& data);

  struct Batch {
    std::vector<SessionEvent> events;  // in id order
    bool closed = false;               // no event will follow these
  };
  // The kept events after `after`, waiting up to `timeout` for the first one.
  Batch WaitAfter(std::uint64_t after, std::chrono::milliseconds timeout) const;
  std::uint64_t LastId() const;
  // The session was deleted or the daemon stops: wakes every waiter, for good.
  void Close();

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<SessionEvent> events_;
  std::uint64_t last_id_ = 0;
  bool closed_ = false;
};

}  // namespace sceam::server
