#include "sceam/server/session_store.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <random>

#include "sceam/server/api_error.hpp"

namespace sceam::server {
namespace {

std::string NowRfc3339() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return buffer;
}

// The path's {id} is the field at fault, so that clients can tell an unknown session from
// an unknown route.
ApiError UnknownSession(const std::string& id) {
  return {404, "not-found", "Not found", "no session '" + id + "'", "id"};
}

}  // namespace

SessionStore::SessionStore(SessionJournal& journal, Metrics& metrics, std::size_t max_sessions)
    : journal_(journal), metrics_(metrics), max_sessions_(max_sessions) {}

SessionStore::Restored SessionStore::Restore() {
  Restored restored;
  for (SessionRecord& record : journal_.Sessions()) {
    SessionConfig config = DecodeStoredConfig(nlohmann::json::parse(record.config));
    auto session = std::make_shared<Session>(SessionInfo{record.id, record.name, record.created_at},
                                             std::move(config), journal_, metrics_);
    restored.entries_mismatched += session->Replay();
    std::unique_lock lock(mutex_);
    sessions_[record.id] = std::move(session);
    ++restored.sessions;
  }
  return restored;
}

std::string SessionStore::NewId() const {
  thread_local std::mt19937_64 random{std::random_device{}()};
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(random()));
  return buffer;
}

std::shared_ptr<Session> SessionStore::Create(std::string name, SessionConfig config) {
  std::unique_lock lock(mutex_);
  if (sessions_.size() >= max_sessions_) {
    throw ApiError::Conflict("session-limit", "this daemon holds at most " +
                                                  std::to_string(max_sessions_) +
                                                  " sessions; delete one first");
  }
  std::string id = NewId();
  while (sessions_.contains(id)) id = NewId();
  SessionInfo info{id, std::move(name), NowRfc3339()};
  try {
    journal_.CreateSession(
        {info.id, info.name, info.created_at, EncodeSessionConfig(config).dump()});
  } catch (const std::exception& error) {
    throw ApiError::Unavailable(std::string("the session could not be stored: ") + error.what());
  }
  auto session = std::make_shared<Session>(std::move(info), std::move(config), journal_, metrics_);
  sessions_[id] = session;
  return session;
}

std::shared_ptr<Session> SessionStore::Find(const std::string& id) const {
  std::shared_lock lock(mutex_);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) throw UnknownSession(id);
  return it->second;
}

std::vector<std::shared_ptr<Session>> SessionStore::List() const {
  std::shared_lock lock(mutex_);
  std::vector<std::shared_ptr<Session>> sessions;
  for (const auto& [id, session] : sessions_) sessions.push_back(session);
  return sessions;
}

void SessionStore::Delete(const std::string& id) {
  const std::shared_ptr<Session> session = Find(id);
  session->Delete();  // a 503 here keeps the session listed, as it is in the journal
  std::unique_lock lock(mutex_);
  const auto it = sessions_.find(id);
  if (it != sessions_.end() && it->second == session) sessions_.erase(it);
}

std::size_t SessionStore::size() const {
  std::shared_lock lock(mutex_);
  return sessions_.size();
}

}  // namespace sceam::server
