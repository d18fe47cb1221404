#include "sceam/scan/laser_scan.hpp"

namespace sceam {

std::vector<Point2> ScanPoints(const LaserScan& scan, double max_range_m) {
  std::vector<Point2> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float range = scan.ranges[i];
    if (!scan.IsReturn(range) || range > max_range_m) continue;
    const double angle = scan.BeamAngle(i);
    points.emplace_back(range * std::cos(angle), range * std::sin(angle));
  }
  return points;
}

}  // namespace sceam
