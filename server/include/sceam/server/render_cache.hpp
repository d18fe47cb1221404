#pragma once

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace sceam::server {

// Encoded renders (PNG bytes) by key, least recently used dropped first once the total
// exceeds max_bytes. Keys name the session, its revision and every parameter, so an entry
// never goes stale: a new revision is a new key.
class RenderCache {
 public:
  using Bytes = std::shared_ptr<const std::string>;

  explicit RenderCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  Bytes Find(const std::string& key);
  void Put(const std::string& key, Bytes bytes);
  std::size_t bytes() const;

 private:
  struct Entry {
    std::string key;
    Bytes bytes;
  };

  mutable std::mutex mutex_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  std::list<Entry> entries_;  // most recently used first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
};

}  // namespace sceam::server
