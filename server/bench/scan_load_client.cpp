// sceamd-load: POST scan throughput and latency on one session and on several, and the
// latency of a cached GET of viewpoints, against a running sceamd on loopback. Scans are
// ray cast in a 10 m x 6 m room along a loop, encoded before the clock starts, and sent
// over one keep-alive connection per session, either as fast as the daemon answers or
// paced at a fixed rate.

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string host = "127.0.0.1";
  int port = 8080;
  int beams = 720;
  int scans = 2000;
  int sessions = 8;
  double rate_hz = 200.0;
  int viewpoint_gets = 2000;
  std::string plan;
};

// Distance from (x, y) along angle a to the walls of [0, w] x [0, h].
double CastRectangle(double x, double y, double a, double w, double h) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (w - x) / dx);
  if (dx < -1e-12) t = std::min(t, -x / dx);
  if (dy > 1e-12) t = std::min(t, (h - y) / dy);
  if (dy < -1e-12) t = std::min(t, -y / dy);
  return t;
}

std::vector<std::string> MakeScans(int count, int beams) {
  constexpr double kWidth = 10.0, kHeight = 6.0;
  std::vector<std::string> bodies;
  const double increment = 2.0 * std::numbers::pi / beams;
  for (int k = 0; k < count; ++k) {
    // A loop of 400 scans, 0.1 m apart and more: about the 200 scans/s of a real laser.
    const double phase = 2.0 * std::numbers::pi * (k % 400) / 400.0;
    const double x = 5.0 + 3.0 * std::cos(phase), y = 3.0 + 1.5 * std::sin(phase);
    const double theta = std::atan2(1.5 * std::cos(phase), -3.0 * std::sin(phase));
    nlohmann::json ranges = nlohmann::json::array();
    for (int i = 0; i < beams; ++i) {
      const double r =
          CastRectangle(x, y, theta - std::numbers::pi + i * increment, kWidth, kHeight);
      ranges.push_back(std::round(r * 1000.0) / 1000.0);
    }
    bodies.push_back(nlohmann::json{{"seq", k},
                                    {"stamp", 0.005 * k},
                                    {"angle_min", -std::numbers::pi},
                                    {"angle_increment", increment},
                                    {"range_min", 0.05},
                                    {"range_max", 30.0},
                                    {"ranges", ranges},
                                    {"pose", {{"x", x}, {"y", y}, {"theta", theta}}}}
                         .dump());
  }
  return bodies;
}

struct Latencies {
  std::vector<double> ms;
  double seconds = 0.0;
  int errors = 0;

  void Merge(const Latencies& other) {
    ms.insert(ms.end(), other.ms.begin(), other.ms.end());
    errors += other.errors;
  }
  double Quantile(double q) {
    if (ms.empty()) return 0.0;
    std::sort(ms.begin(), ms.end());
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))];
  }
  void Print(const char* what) {
    std::printf(
        "%-44s %6zu req  %8.1f req/s  p50 %6.2f ms  p99 %6.2f ms  max %6.2f ms  errors %d\n", what,
        ms.size(), ms.size() / seconds, Quantile(0.5), Quantile(0.99), Quantile(1.0), errors);
  }
};

std::string CreateSession(httplib::Client& client) {
  auto response = client.Post("/v1/sessions", "{}", "application/json");
  if (!response || response->status != 201) {
    std::fprintf(stderr, "cannot create a session\n");
    std::exit(1);
  }
  return nlohmann::json::parse(response->body)["id"];
}

// Posts every body to one session; rate_hz <= 0 sends as fast as answers come.
Latencies Stream(const Options& options, const std::vector<std::string>& bodies, double rate_hz) {
  httplib::Client client(options.host, options.port);
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);
  const std::string path = "/v1/sessions/" + CreateSession(client) + "/scans";
  Latencies latencies;
  const auto start = Clock::now();
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (rate_hz > 0)
      std::this_thread::sleep_until(start + std::chrono::duration<double>(k / rate_hz));
    const auto sent = Clock::now();
    auto response = client.Post(path.c_str(), bodies[k], "application/json");
    latencies.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    if (!response || response->status != 200) ++latencies.errors;
  }
  latencies.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return latencies;
}

Latencies StreamMany(const Options& options, const std::vector<std::string>& bodies, int sessions,
                     double rate_hz_each) {
  std::vector<Latencies> results(sessions);
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int s = 0; s < sessions; ++s) {
    threads.emplace_back([&, s] { results[s] = Stream(options, bodies, rate_hz_each); });
  }
  for (auto& thread : threads) thread.join();
  Latencies all;
  for (const auto& result : results) all.Merge(result);
  all.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return all;
}

Latencies GetViewpoints(const Options& options, int threads_count) {
  httplib::Client setup(options.host, options.port);
  const std::string id = CreateSession(setup);
  std::string plan =
      R"({"outer": [[0,0],[10,0],[10,6],[0,6]], "holes": [[[4.5,2.5],[4.5,3.5],[5.5,3.5],[5.5,2.5]]]})";
  if (!options.plan.empty()) {
    std::FILE* file = std::fopen(options.plan.c_str(), "rb");
    if (file == nullptr) std::exit(1);
    plan.clear();
    char buffer[65536];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;)
      plan.append(buffer, n);
    std::fclose(file);
  }
  setup.Put(("/v1/sessions/" + id + "/floorplan").c_str(), plan, "application/json");
  const std::string path = "/v1/sessions/" + id + "/viewpoints";
  setup.Get(path.c_str());  // computes and caches the revision
  std::vector<Latencies> results(threads_count);
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int t = 0; t < threads_count; ++t) {
    threads.emplace_back([&, t] {
      httplib::Client client(options.host, options.port);
      client.set_keep_alive(true);
      client.set_tcp_nodelay(true);
      for (int i = 0; i < options.viewpoint_gets / threads_count; ++i) {
        const auto sent = Clock::now();
        auto response = client.Get(path.c_str());
        results[t].ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
        if (!response || response->status != 200) ++results[t].errors;
      }
    });
  }
  for (auto& thread : threads) thread.join();
  Latencies all;
  for (const auto& result : results) all.Merge(result);
  all.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"sceamd-load: scan ingestion and cached-read load against a running sceamd"};
  app.add_option("--host", options.host)->capture_default_str();
  app.add_option("--port", options.port)->capture_default_str();
  app.add_option("--beams", options.beams, "Beams per scan")->capture_default_str();
  app.add_option("--scans", options.scans, "Scans per session")->capture_default_str();
  app.add_option("--sessions", options.sessions, "Sessions of the parallel runs")
      ->capture_default_str();
  app.add_option("--rate", options.rate_hz, "Paced rate per session, scans/s")
      ->capture_default_str();
  app.add_option("--viewpoint-gets", options.viewpoint_gets)->capture_default_str();
  app.add_option("--plan", options.plan,
                 "Floor plan JSON for the viewpoint GETs (default: a room)");
  CLI11_PARSE(app, argc, argv);

  const std::vector<std::string> bodies = MakeScans(options.scans, options.beams);
  std::printf("%d-beam scans, %zu bytes of JSON each\n", options.beams, bodies.front().size());
  const std::string sessions = std::to_string(options.sessions);
  const std::string rate = std::to_string(static_cast<int>(options.rate_hz));
  Stream(options, std::vector<std::string>(bodies.begin(), bodies.begin() + 50), 0);  // warm-up
  Stream(options, bodies, 0).Print("POST scan, 1 session, unpaced");
  Stream(options, bodies, options.rate_hz)
      .Print(("POST scan, 1 session, paced " + rate + "/s").c_str());
  StreamMany(options, bodies, options.sessions, 0)
      .Print(("POST scan, " + sessions + " sessions, unpaced").c_str());
  StreamMany(options, bodies, options.sessions, options.rate_hz / options.sessions)
      .Print(("POST scan, " + sessions + " sessions, paced " + rate + "/s in all").c_str());
  GetViewpoints(options, 1).Print("GET viewpoints (cached), 1 client");
  GetViewpoints(options, options.sessions)
      .Print(("GET viewpoints (cached), " + sessions + " clients").c_str());
  return 0;
}
