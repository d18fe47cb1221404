#include "sceam/server/daemon.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include "sceam/server/httplib.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "sceam/server/api_routes.hpp"
#include "sceam/server/bearer_auth.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/route_table.hpp"
#include "sceam/server/session_journal.hpp"
#include "sceam/server/session_store.hpp"

namespace sceam::server {
namespace {

// An exclusive flock on data_dir/sceamd.lock for the daemon's lifetime: two daemons on
// one journal would each hold sessions the other does not see.
class DataDirLock {
 public:
  explicit DataDirLock(const std::filesystem::path& dir) {
    const std::string file = (dir / "sceamd.lock").string();
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + file);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw std::runtime_error("another sceamd is using " + dir.string());
    }
  }
  ~DataDirLock() { ::close(fd_); }
  DataDirLock(const DataDirLock&) = delete;
  DataDirLock& operator=(const DataDirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

nlohmann::json DaemonOptions::ToJson() const {
  return {{"bind", bind},
          {"port", port},
          {"data_dir", data_dir.string()},
          {"sync", sync_full ? "full" : "normal"},
          {"token", token.empty() ? "" : "(set)"},
          {"protect_reads", protect_reads},
          {"threads", threads},
          {"max_streams", max_streams},
          {"stream_heartbeat_s", stream_heartbeat_s},
          {"max_body_mb", max_body_mb},
          {"max_sessions", max_sessions},
          {"max_grid_cells", max_grid_cells},
          {"keep_alive_s", keep_alive_s},
          {"keep_alive_requests", keep_alive_requests},
          {"listen_backlog", listen_backlog},
          {"web_root", web_root.string()}};
}

struct Daemon::State {
  std::unique_ptr<DataDirLock> lock;
  std::unique_ptr<SessionJournal> journal;
  Metrics metrics;
  std::unique_ptr<SessionStore> store;
  std::unique_ptr<BearerAuth> auth;
  std::unique_ptr<EventStreams> streams;
  std::unique_ptr<ApiServices> services;
  std::unique_ptr<RouteTable> routes;
  httplib::Server server;
  int listen_fd = -1;
  std::atomic<bool> stop_requested{false};
};

Daemon::Daemon(DaemonOptions options, const EventLog& log)
    : options_(std::move(options)), log_(log), state_(std::make_unique<State>()) {}

Daemon::~Daemon() = default;

void Daemon::Restore() {
  std::filesystem::create_directories(options_.data_dir);
  state_->lock = std::make_unique<DataDirLock>(options_.data_dir);
  state_->journal = std::make_unique<SessionJournal>(
      options_.data_dir / "sceam.db",
      options_.sync_full ? SessionJournal::Sync::kFull : SessionJournal::Sync::kNormal);
  state_->store =
      std::make_unique<SessionStore>(*state_->journal, state_->metrics, options_.max_sessions);
  SessionStore& store = *state_->store;
  state_->metrics.SetSessionCount([&store] { return store.size(); });
  const auto start = std::chrono::steady_clock::now();
  const SessionStore::Restored restored = store.Restore();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log_.Info("sessions restored", {{"sessions", restored.sessions},
                                  {"seconds", seconds},
                                  {"data_dir", options_.data_dir.string()}});
  if (restored.entries_mismatched > 0) {
    log_.Warn("replay disagreed with the journal's recorded outcomes",
              {{"entries", restored.entries_mismatched}});
  }
}

int Daemon::Bind() {
  State& state = *state_;
  const std::size_t max_body_bytes = options_.max_body_mb * 1024 * 1024;
  state.auth = std::make_unique<BearerAuth>(options_.token, options_.protect_reads);
  state.services = std::make_unique<ApiServices>(
      ApiServices{*state.store, state.metrics, options_.max_grid_cells, options_.web_root});
  state.streams = std::make_unique<EventStreams>(static_cast<std::size_t>(options_.max_streams));
  state.services->streams = state.streams.get();
  state.services->stream_heartbeat = std::chrono::seconds(options_.stream_heartbeat_s);
  state.routes = std::make_unique<RouteTable>(state.metrics, *state.auth, log_, max_body_bytes);
  AddSystemRoutes(*state.routes, *state.services);
  AddSessionRoutes(*state.routes, *state.services);
  AddMapRoutes(*state.routes, *state.services);
  AddRenderRoutes(*state.routes, *state.services);
  AddDecisionRoutes(*state.routes, *state.services);
  AddTransferRoutes(*state.routes, *state.services);

  httplib::Server& server = state.server;
  const int threads = std::max(options_.threads, options_.max_streams + kWorkersBesideStreams);
  server.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<std::size_t>(threads));
  };
  server.set_keep_alive_timeout(options_.keep_alive_s);
  server.set_keep_alive_max_count(static_cast<std::size_t>(options_.keep_alive_requests));
  server.set_read_timeout(5, 0);
  server.set_write_timeout(5, 0);
  server.set_tcp_nodelay(true);
  server.set_payload_max_length(max_body_bytes);
  server.set_socket_options([&state](socket_t fd) {
    int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    state.listen_fd = fd;
  });
  if (!options_.web_root.empty() && std::filesystem::is_directory(options_.web_root)) {
    server.set_mount_point("/", options_.web_root.string());
  }
  state.routes->Install(server);

  int port = options_.port;
  if (port == 0) {
    port = server.bind_to_any_port(options_.bind);
    if (port < 0) throw std::runtime_error("cannot bind " + options_.bind);
  } else if (!server.bind_to_port(options_.bind, port)) {
    throw std::runtime_error("cannot bind " + options_.bind + ":" + std::to_string(port));
  }
  // Linux lets listen() on a listening socket change its backlog: httplib's 5 would drop
  // connections when more clients than that connect at once.
  if (state.listen_fd >= 0) ::listen(state.listen_fd, options_.listen_backlog);
  return port;
}

bool Daemon::Run() {
  if (state_->stop_requested) return true;
  // httplib's stop() acts only on a running server, so a SIGTERM between Bind and the
  // accept loop would be lost and the daemon would never stop: the watcher repeats the
  // stop once the loop runs. Stop() sets the flag before it stops, so either it or the
  // watcher sees a running server.
  std::atomic<bool> returned{false};
  std::thread watcher([this, &returned] {
    while (!returned && !state_->server.is_running()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (state_->stop_requested) state_->server.stop();
  });
  const bool listened = state_->server.listen_after_bind();
  returned = true;
  watcher.join();
  return listened;
}

void Daemon::Stop() {
  state_->stop_requested = true;
  // Open streams wait for events; they must return before the pool can be joined.
  if (state_->streams) state_->streams->Stop();
  if (state_->store) {
    for (const auto& session : state_->store->List()) session->events().Close();
  }
  state_->server.stop();
}

}  // namespace sceam::server
