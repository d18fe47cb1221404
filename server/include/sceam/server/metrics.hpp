#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <tuple>

namespace sceam::server {

// The daemon's counters in Prometheus' text exposition format: requests and latency
// histograms per route (the route's pattern, so that label values stay few), pipeline
// stage times, scans ingested, sessions open, journal replay mismatches.
class Metrics {
 public:
  static constexpr std::array<double, 14> kBucketsS = {
      0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0};

  void ObserveRequest(std::string_view method, std::string_view route, int status, double seconds);
  void ObserveStage(std::string_view stage, double seconds);
  void AddScansIngested(std::uint64_t count) { scans_ingested_ += count; }
  void AddReplayMismatches(std::uint64_t count) { replay_mismatches_ += count; }
  void SetSessionCount(std::function<std::size_t()> count) { session_count_ = std::move(count); }

  std::string RenderPrometheus() const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kBucketsS.size()> buckets{};  // non-cumulative
    std::uint64_t count = 0;
    double sum = 0.0;
    void Observe(double seconds);
  };

  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::map<std::pair<std::string, std::string>, Histogram> latency_;
  std::map<std::string, Histogram> stages_;
  std::atomic<std::uint64_t> scans_ingested_ = 0;
  std::atomic<std::uint64_t> replay_mismatches_ = 0;
  std::function<std::size_t()> session_count_;
};

}  // namespace sceam::server
