#include "sceam/server/render_cache.hpp"

namespace sceam::server {

RenderCache::Bytes RenderCache::Find(const std::string& key) {
  std::lock_guard lock(mutex_);
  const auto found = index_.find(key);
  if (found == index_.end()) return nullptr;
  entries_.splice(entries_.begin(), entries_, found->second);
  return found->second->bytes;
}

void RenderCache::Put(const std::string& key, Bytes bytes) {
  std::lock_guard lock(mutex_);
  if (index_.contains(key) || bytes->size() > max_bytes_) return;
  bytes_ += bytes->size();
  entries_.push_front({key, std::move(bytes)});
  index_[key] = entries_.begin();
  while (bytes_ > max_bytes_) {
    bytes_ -= entries_.back().bytes->size();
    index_.erase(entries_.back().key);
    entries_.pop_back();
  }
}

std::size_t RenderCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace sceam::server
