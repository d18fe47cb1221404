#pragma once

#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>

#include "sceam/exploration/viewpoint_detector.hpp"

namespace sceam::server {

// The visibility mesh and viewpoints of a session's latest asked-for revision. The first
// caller for a revision computes them (outside the session's lock, which stays free for
// scans); callers that arrive meanwhile wait for that result instead of computing again.
class ViewpointCache {
 public:
  struct Computed {
    ViewpointResult result;
    double seconds = 0.0;
  };
  using Result = std::shared_ptr<const Computed>;

  // `compute` runs at most once per revision (unless it throws, when the next caller
  // tries again).
  Result Get(std::uint64_t revision, const std::function<Computed()>& compute);
  // Whether revision's result is ready without computing.
  bool Has(std::uint64_t revision);

 private:
  std::mutex mutex_;
  std::optional<std::uint64_t> revision_;
  std::shared_future<Result> result_;
};

}  // namespace sceam::server
