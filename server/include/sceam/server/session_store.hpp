#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <shared_mutex>
#include <string>
#include <vector>

#include "sceam/server/metrics.hpp"
#include "sceam/server/session.hpp"
#include "sceam/server/session_journal.hpp"

namespace sceam::server {

// The open sessions by id. Its lock guards only the index: a request looks its session up
// and then works under that session's own lock, so sessions never wait for each other.
class SessionStore {
 public:
  SessionStore(SessionJournal& journal, Metrics& metrics, std::size_t max_sessions);

  struct Restored {
    std::size_t sessions = 0;
    std::size_t entries_mismatched = 0;
  };
  // Rebuilds every journaled session (at startup, before the daemon listens).
  Restored Restore();

  // 409 when max_sessions are open.
  std::shared_ptr<Session> Create(std::string name, SessionConfig config);
  // 404 for an unknown id.
  std::shared_ptr<Session> Find(const std::string& id) const;
  std::vector<std::shared_ptr<Session>> List() const;
  void Delete(const std::string& id);
  std::size_t size() const;

 private:
  std::string NewId() const;

  SessionJournal& journal_;
  Metrics& metrics_;
  const std::size_t max_sessions_;
  mutable std::shared_mutex mutex_;
  std::map<std::string, std::shared_ptr<Session>> sessions_;
};

}  // namespace sceam::server
