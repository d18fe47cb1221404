// sceamd: the sceam mapping service. Flags, logging and signals; everything else is the
// sceam_server library.

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "sceam/server/daemon.hpp"
#include "sceam/server/event_log.hpp"
#include "sceam/server/response_codec.hpp"
#include "sceam/server/session_config.hpp"

#ifndef SCEAM_WEB_STATIC_DIR
#define SCEAM_WEB_STATIC_DIR ""
#endif

namespace {

void AddFlags(CLI::App& app, sceam::server::DaemonOptions& options, std::string& sync,
              std::string& log_format, std::string& log_level, bool& print_config) {
  app.add_option("--bind", options.bind, "Address to listen on (loopback by default)")
      ->capture_default_str();
  app.add_option("--port", options.port, "TCP port; 0 picks a free one and prints it")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--data-dir", options.data_dir,
                 "Directory of the session database (SQLite, WAL); created if missing")
      ->capture_default_str();
  app.add_option("--sync", sync,
                 "full: every acknowledged change survives a power loss (fsync per commit); "
                 "normal: it survives a crash or kill -9 of sceamd, and commits are faster")
      ->capture_default_str()
      ->check(CLI::IsMember({"full", "normal"}));
  app.add_option("--token", options.token,
                 "Bearer token that mutating requests must present; empty: no authentication")
      ->envname("SCEAM_TOKEN");
  app.add_flag("--protect-reads", options.protect_reads,
               "With a token, require it for reads as well");
  app.add_option("--threads", options.threads,
                 "HTTP worker threads; every open keep-alive connection holds one")
      ->capture_default_str()
      ->check(CLI::Range(2, 1024));
  app.add_option("--max-streams", options.max_streams,
                 "Most event streams open at once (503 beyond); the worker pool is grown to "
                 "this plus 8 so that streams never starve other requests")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--stream-heartbeat-s", options.stream_heartbeat_s,
                 "Seconds between keep-alive comments on an idle event stream")
      ->capture_default_str()
      ->check(CLI::Range(1, 300));
  app.add_option("--max-body-mb", options.max_body_mb,
                 "Largest request body in MiB, chunked or not (413 beyond)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_option("--max-sessions", options.max_sessions, "Most sessions held at once (409 beyond)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--max-grid-cells", options.max_grid_cells,
                 "Largest occupancy grid a session may grow to, in cells")
      ->capture_default_str()
      ->check(CLI::Range(1000, 16'000'000));
  app.add_option("--keep-alive-s", options.keep_alive_s,
                 "Seconds an idle keep-alive connection is kept (it holds a worker meanwhile)")
      ->capture_default_str()
      ->check(CLI::Range(1, 60));
  app.add_option("--web-root", options.web_root, "Directory served at /")->capture_default_str();
  app.add_option("--log-format", log_format, "Log lines as text or as JSON objects")
      ->capture_default_str()
      ->check(CLI::IsMember({"text", "json"}));
  app.add_option("--log-level", log_level, "Least severe level logged (requests are info)")
      ->capture_default_str()
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
  app.add_flag("--print-config", print_config,
               "Print the effective daemon settings and a session's default config as JSON, "
               "then exit");
}

bool IsLoopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.starts_with("127.");
}

// Waits for SIGINT or SIGTERM on its own thread (blocked in every other thread), then
// stops the server so that main returns and closes the journal cleanly.
void StopOnSignal(sceam::server::Daemon& daemon, const sceam::server::EventLog& log) {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  std::thread([signals, &daemon, &log] {
    int signal = 0;
    sigwait(&signals, &signal);
    log.Info("stopping", {{"signal", signal}});
    daemon.Stop();
  }).detach();
}

}  // namespace

int main(int argc, char** argv) {
  sceam::server::DaemonOptions options;
  options.web_root = SCEAM_WEB_STATIC_DIR;
  std::string sync = "normal";  // kill -9 safe; "full" adds power-loss safety at ~8 ms a commit
  std::string log_format = "text";
  std::string log_level = "info";
  bool print_config = false;
  CLI::App app{"sceamd: the sceam mapping service (REST, see /v1/openapi.yaml)"};
  AddFlags(app, options, sync, log_format, log_level, print_config);
  CLI11_PARSE(app, argc, argv);
  options.sync_full = sync == "full";

  if (print_config) {
    const sceam::server::SessionConfig defaults =
        sceam::server::DecodeSessionConfig(nullptr, options.max_grid_cells);
    std::cout << nlohmann::json{{"daemon", options.ToJson()},
                                {"session_defaults", sceam::server::EncodeSessionConfig(defaults)}}
                     .dump(2)
              << std::endl;
    return 0;
  }

  // Block the stop signals before any thread starts, so that only the waiter sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  // Past a file-size limit a write fails with EFBIG, which SQLite reports like a full disk
  // (a 503); the default action would kill the daemon instead.
  std::signal(SIGXFSZ, SIG_IGN);

  auto logger =
      std::make_shared<spdlog::logger>("sceamd", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_level(spdlog::level::from_str(log_level));
  logger->flush_on(spdlog::level::info);
  const sceam::server::EventLog log(logger, log_format == "json"
                                                ? sceam::server::EventLog::Format::kJson
                                                : sceam::server::EventLog::Format::kText);
  try {
    sceam::server::Daemon daemon(options, log);
    daemon.Restore();
    const int port = daemon.Bind();
    StopOnSignal(daemon, log);
    if (options.token.empty() && !IsLoopback(options.bind)) {
      log.Warn(
          "listening beyond loopback without a token: anyone who reaches this address "
          "can change and delete sessions; set --token or SCEAM_TOKEN",
          {{"bind", options.bind}});
    }
    log.Info("listening", {{"url", "http://" + options.bind + ":" + std::to_string(port) + "/"},
                           {"threads", options.threads},
                           {"auth", options.token.empty() ? "off" : "bearer"}});
    // One machine-readable line on stdout for scripts and tests that start on port 0.
    std::printf("sceamd listening on http://%s:%d/\n", options.bind.c_str(), port);
    std::fflush(stdout);
    if (!daemon.Run()) {
      log.Error("the listener failed");
      return 1;
    }
    log.Info("stopped");
  } catch (const std::exception& error) {
    log.Error("cannot start", {{"error", error.what()}});
    return 1;
  }
  return 0;
}
