#include "sceam/server/metrics.hpp"

#include <sstream>

namespace sceam::server {
namespace {

// Label values are route patterns and stage names, but escape anyway.
std::string Label(std::string_view value) {
  std::string escaped;
  for (const char c : value) {
    if (c == '\\' || c == '"') escaped += '\\';
    if (c == '\n') {
      escaped += "\\n";
      continue;
    }
    escaped += c;
  }
  return escaped;
}

template <typename Histogram>
void WriteHistogram(std::ostringstream& out, const std::string& name, const std::string& labels,
                    const Histogram& histogram, const auto& bounds) {
  std::uint64_t cumulative = 0;
  const std::string prefix = labels.empty() ? "" : labels + ",";
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    cumulative += histogram.buckets[i];
    out << name << "_bucket{" << prefix << "le=\"" << bounds[i] << "\"} " << cumulative << "\n";
  }
  out << name << "_bucket{" << prefix << "le=\"+Inf\"} " << histogram.count << "\n";
  out << name << "_sum{" << labels << "} " << histogram.sum << "\n";
  out << name << "_count{" << labels << "} " << histogram.count << "\n";
}

}  // namespace

void Metrics::Histogram::Observe(double seconds) {
  for (std::size_t i = 0; i < kBucketsS.size(); ++i) {
    if (seconds <= kBucketsS[i]) {
      ++buckets[i];
      break;
    }
  }
  ++count;
  sum += seconds;
}

void Metrics::ObserveRequest(std::string_view method, std::string_view route, int status,
                             double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{std::string(method), std::string(route), status}];
  latency_[{std::string(method), std::string(route)}].Observe(seconds);
}

void Metrics::ObserveStage(std::string_view stage, double seconds) {
  std::lock_guard lock(mutex_);
  stages_[std::string(stage)].Observe(seconds);
}

std::string Metrics::RenderPrometheus() const {
  const std::size_t sessions = session_count_ ? session_count_() : 0;  // before our lock
  std::ostringstream out;
  out.precision(9);
  std::lock_guard lock(mutex_);
  out << "# HELP sceam_http_requests_total HTTP requests by method, route pattern and status.\n"
         "# TYPE sceam_http_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    const auto& [method, route, status] = key;
    out << "sceam_http_requests_total{method=\"" << Label(method) << "\",route=\"" << Label(route)
        << "\",status=\"" << status << "\"} " << count << "\n";
  }
  out << "# HELP sceam_http_request_duration_seconds Time from the request's headers to its "
         "response, by route pattern.\n"
         "# TYPE sceam_http_request_duration_seconds histogram\n";
  for (const auto& [key, histogram] : latency_) {
    WriteHistogram(out, "sceam_http_request_duration_seconds",
                   "method=\"" + Label(key.first) + "\",route=\"" + Label(key.second) + "\"",
                   histogram, kBucketsS);
  }
  out << "# HELP sceam_pipeline_stage_seconds Time spent in each stage of the mapping and "
         "viewpoint pipelines.\n"
         "# TYPE sceam_pipeline_stage_seconds histogram\n";
  for (const auto& [stage, histogram] : stages_) {
    WriteHistogram(out, "sceam_pipeline_stage_seconds", "stage=\"" + Label(stage) + "\"", histogram,
                   kBucketsS);
  }
  out << "# HELP sceam_scans_ingested_total Scans applied to sessions (retries excluded).\n"
         "# TYPE sceam_scans_ingested_total counter\n"
         "sceam_scans_ingested_total "
      << scans_ingested_.load() << "\n";
  out << "# HELP sceam_replay_mismatches_total Journal entries whose replay gave another "
         "result than the original (expected 0).\n"
         "# TYPE sceam_replay_mismatches_total counter\n"
         "sceam_replay_mismatches_total "
      << replay_mismatches_.load() << "\n";
  out << "# HELP sceam_sessions Sessions open.\n# TYPE sceam_sessions gauge\n"
         "sceam_sessions "
      << sessions << "\n";
  return out.str();
}

}  // namespace sceam::server
