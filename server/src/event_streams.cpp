#include "sceam/server/event_streams.hpp"

namespace sceam::server {

std::shared_ptr<void> EventStreams::TryOpen() {
  if (stopping_) return nullptr;
  std::size_t open = open_.load();
  do {
    if (open >= max_streams_) return nullptr;
  } while (!open_.compare_exchange_weak(open, open + 1));
  return std::shared_ptr<EventStreams>(this, [](EventStreams* streams) { --streams->open_; });
}

}  // namespace sceam::server
