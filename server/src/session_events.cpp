#include "sceam/server/session_events.hpp"

#include <algorithm>

namespace sceam::server {

void SessionEvents::Publish(std::string type, const nlohmann::json& data) {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    events_.push_back({++last_id_, std::move(type), data.dump()});
    if (events_.size() > capacity_) events_.pop_front();
  }
  changed_.notify_all();
}

SessionEvents::Batch SessionEvents::WaitAfter(std::uint64_t after,
                                              std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || last_id_ > after; });
  Batch batch;
  batch.closed = closed_;
  const auto first = std::find_if(events_.begin(), events_.end(),
                                  [after](const SessionEvent& event) { return event.id > after; });
  batch.events.assign(first, events_.end());
  return batch;
}

std::uint64_t SessionEvents::LastId() const {
  std::lock_guard lock(mutex_);
  return last_id_;
}

void SessionEvents::Close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

}  // namespace sceam::server
