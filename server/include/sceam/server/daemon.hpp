#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "sceam/server/event_log.hpp"

namespace httplib {
class Server;
}

namespace sceam::server {

// sceamd's settings (its command line); the defaults are the flags' defaults.
struct DaemonOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;  // 0: any free port (the bound one is reported)
  std::filesystem::path data_dir = "data";
  bool sync_full = true;       // fsync every commit (power-loss safe); false: kill -9 safe
  std::string token;           // empty: no authentication
  bool protect_reads = false;  // with a token: reads need it too
  int threads = 32;            // HTTP workers; each open keep-alive connection holds one
  // Open event streams (GET .../events), each holding a worker; the pool is grown to
  // max_streams + kWorkersBesideStreams when `threads` is smaller.
  int max_streams = 16;
  int stream_heartbeat_s = 15;  // a comment line this often finds clients that went away
  std::size_t max_body_mb = 64;
  std::size_t max_sessions = 64;
  std::size_t max_grid_cells = 16'000'000;  // cap on a session's mapping.grid.max_cells
  int keep_alive_s = 2;                     // idle keep-alive connections are closed after this
  int keep_alive_requests = 100;
  int listen_backlog = 512;  // httplib 0.11 listens with 5; widened after bind
  std::filesystem::path web_root;

  nlohmann::json ToJson() const;  // for --print-config; the token is redacted
};

// Workers kept for everything but event streams (health checks, scans, plans).
inline constexpr int kWorkersBesideStreams = 8;

// The daemon: the journal under data_dir (locked against a second daemon), the sessions
// it restores, and an httplib server with its own worker pool, short keep-alive, and
// bounded bodies.
class Daemon {
 public:
  Daemon(DaemonOptions options, const EventLog& log);
  ~Daemon();

  // Opens the journal and replays every session. Throws std::runtime_error when the data
  // directory cannot be used.
  void Restore();
  // Binds; returns the bound port. Throws when the address is taken.
  int Bind();
  // Serves until Stop(); returns false when the listener failed.
  bool Run();
  void Stop();

 private:
  struct State;
  DaemonOptions options_;
  const EventLog& log_;
  std::unique_ptr<State> state_;
};

}  // namespace sceam::server
