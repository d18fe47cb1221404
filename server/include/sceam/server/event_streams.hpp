#pragma once

#include <atomic>
#include <cstddef>
#include <memory>

namespace sceam::server {

// The daemon's open event streams. Each holds one HTTP worker for as long as it is open,
// so their number is capped below the worker pool (Daemon sizes the pool above the cap):
// past the cap a stream is refused with 503 rather than starve /healthz and scans.
class EventStreams {
 public:
  explicit EventStreams(std::size_t max_streams) : max_streams_(max_streams) {}

  // A slot held until the returned token is destroyed; null when every slot is taken or
  // the daemon stops.
  std::shared_ptr<void> TryOpen();
  std::size_t open() const { return open_.load(); }
  std::size_t max_streams() const { return max_streams_; }

  // Streams end at their next wake-up (Daemon::Stop wakes them).
  void Stop() { stopping_ = true; }
  bool stopping() const { return stopping_.load(); }

 private:
  const std::size_t max_streams_;
  std::atomic<std::size_t> open_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace sceam::server
