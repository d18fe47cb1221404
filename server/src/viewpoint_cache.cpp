#include "sceam/server/viewpoint_cache.hpp"

namespace sceam::server {

ViewpointCache::Result ViewpointCache::Get(std::uint64_t revision,
                                           const std::function<Computed()>& compute) {
  std::promise<Result> promise;
  {
    std::unique_lock lock(mutex_);
    if (revision_ == revision) {
      std::shared_future<Result> pending = result_;
      lock.unlock();
      return pending.get();
    }
    if (revision_ && revision < *revision_) {
      // A late reader of an older revision: answer it without evicting the newer result.
      lock.unlock();
      return std::make_shared<const Computed>(compute());
    }
    revision_ = revision;
    result_ = promise.get_future().share();
  }
  try {
    Result result = std::make_shared<const Computed>(compute());
    promise.set_value(result);
    return result;
  } catch (...) {
    promise.set_exception(std::current_exception());
    std::lock_guard lock(mutex_);
    if (revision_ == revision) revision_.reset();
    throw;
  }
}

bool ViewpointCache::Has(std::uint64_t revision) {
  std::lock_guard lock(mutex_);
  return revision_ == revision &&
         result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace sceam::server
