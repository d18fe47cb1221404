#include "sceam/simulation/path_repetition.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace sceam {

std::vector<Point2> ResamplePath(const std::vector<Point2>& path, double spacing_m) {
  std::vector<Point2> samples;
  if (path.empty()) return samples;
  samples.push_back(path.front());
  double to_next = spacing_m;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Point2 a = path[i - 1], edge = path[i] - path[i - 1];
    const double length = edge.norm();
    double at = to_next;
    while (at <= length) {
      samples.push_back(a + edge * (at / length));
      at += spacing_m;
    }
    to_next = at - length;
  }
  if ((samples.back() - path.back()).norm() > 1e-9) samples.push_back(path.back());
  return samples;
}

double PathRepetition(const std::vector<Point2>& path, const PathRepetitionOptions& options) {
  const std::vector<Point2> samples = ResamplePath(path, options.spacing_m);
  if (samples.size() < 2) return 0.0;
  // Samples join the hash once they are more than the window behind the current one.
  const auto window =
      static_cast<std::size_t>(std::ceil(2.0 * options.radius_m / options.spacing_m));
  const double cell = options.radius_m;
  auto key = [&](long long x, long long y) { return (x << 32) ^ (y & 0xffffffffLL); };
  std::unordered_map<long long, std::vector<std::size_t>> hash;
  std::size_t repeated = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > window) {
      const Point2& old = samples[i - window - 1];
      hash[key(std::llround(std::floor(old.x() / cell)), std::llround(std::floor(old.y() / cell)))]
          .push_back(i - window - 1);
    }
    const long long cx = std::llround(std::floor(samples[i].x() / cell));
    const long long cy = std::llround(std::floor(samples[i].y() / cell));
    bool near = false;
    for (long long dy = -1; dy <= 1 && !near; ++dy) {
      for (long long dx = -1; dx <= 1 && !near; ++dx) {
        const auto bucket = hash.find(key(cx + dx, cy + dy));
        if (bucket == hash.end()) continue;
        for (std::size_t j : bucket->second) {
          if ((samples[j] - samples[i]).squaredNorm() <= options.radius_m * options.radius_m) {
            near = true;
            break;
          }
        }
      }
    }
    if (near) ++repeated;
  }
  return static_cast<double>(repeated) / static_cast<double>(samples.size());
}

}  // namespace sceam
