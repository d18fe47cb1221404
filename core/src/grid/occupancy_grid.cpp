#include "sceam/grid/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sceam/grid/ray_casting.hpp"

namespace sceam {
namespace {

// Grows by at least this many cells (or half the size) per side, so that a robot driving
// into new space copies the grid O(log) times, not once per scan.
constexpr int kGrowthCells = 64;

}  // namespace

double LogOddsFromProbability(double probability) {
  return std::log(probability / (1.0 - probability));
}

double ProbabilityFromLogOdds(double log_odds) { return 1.0 / (1.0 + std::exp(-log_odds)); }

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options) : options_(options) {
  if (options_.region) {
    const double res = options_.resolution_m;
    const CellBox box{static_cast<int>(std::floor(options_.region->min.x() / res)),
                      static_cast<int>(std::floor(options_.region->min.y() / res)),
                      static_cast<int>(std::ceil(options_.region->max.x() / res)) - 1,
                      static_cast<int>(std::ceil(options_.region->max.y() / res)) - 1};
    Resize(box);
  }
}

Point2 OccupancyGrid::OriginM() const {
  return {origin_.x * options_.resolution_m, origin_.y * options_.resolution_m};
}

BoundingBox OccupancyGrid::Extent() const {
  const Point2 origin = OriginM();
  return {origin, origin + Point2(width_, height_) * options_.resolution_m};
}

CellIndex OccupancyGrid::CellAt(const Point2& point) const {
  return {static_cast<int>(std::floor(point.x() / options_.resolution_m)),
          static_cast<int>(std::floor(point.y() / options_.resolution_m))};
}

Point2 OccupancyGrid::CellCenter(const CellIndex& cell) const {
  return {(cell.x + 0.5) * options_.resolution_m, (cell.y + 0.5) * options_.resolution_m};
}

bool OccupancyGrid::Contains(const CellIndex& cell) const {
  return cell.x >= origin_.x && cell.y >= origin_.y && cell.x < origin_.x + width_ &&
         cell.y < origin_.y + height_;
}

float OccupancyGrid::LogOdds(const CellIndex& cell) const {
  if (!Contains(cell)) return std::numeric_limits<float>::quiet_NaN();
  return cells_[Index(cell.x - origin_.x, cell.y - origin_.y)].log_odds;
}

std::optional<double> OccupancyGrid::Probability(const CellIndex& cell) const {
  const float log_odds = LogOdds(cell);
  if (std::isnan(log_odds)) return std::nullopt;
  return ProbabilityFromLogOdds(log_odds);
}

std::optional<double> OccupancyGrid::NoReturnRange(const LaserScan& scan, std::size_t i) const {
  if (options_.no_return_clears) return scan.range_max_m;
  if (options_.no_return_clear_m <= 0.0 || i == 0 || i + 1 >= scan.ranges.size()) {
    return std::nullopt;
  }
  if (scan.IsReturn(scan.ranges[i - 1]) || scan.IsReturn(scan.ranges[i + 1])) return std::nullopt;
  return std::min(options_.no_return_clear_m, scan.range_max_m);
}

std::optional<OccupancyGrid::CellBox> OccupancyGrid::ScanCells(const LaserScan& scan,
                                                               const Pose2& sensor_pose) const {
  const double res = options_.resolution_m;
  double min_x = sensor_pose.x, max_x = sensor_pose.x;
  double min_y = sensor_pose.y, max_y = sensor_pose.y;
  const double c = std::cos(sensor_pose.theta), s = std::sin(sensor_pose.theta);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const std::optional<double> range =
        scan.IsReturn(scan.ranges[i]) ? scan.ranges[i] : NoReturnRange(scan, i);
    if (!range) continue;
    const double angle = scan.BeamAngle(i);
    const double bx = *range * std::cos(angle), by = *range * std::sin(angle);
    const double x = sensor_pose.x + c * bx - s * by, y = sensor_pose.y + s * bx + c * by;
    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
  // Far beyond any grid we would allocate (and beyond int): let the cap reject it.
  constexpr double kLimit = 1e9;
  if (std::max({std::abs(min_x), std::abs(max_x), std::abs(min_y), std::abs(max_y)}) / res >
      kLimit) {
    return std::nullopt;
  }
  return CellBox{
      static_cast<int>(std::floor(min_x / res)), static_cast<int>(std::floor(min_y / res)),
      static_cast<int>(std::floor(max_x / res)), static_cast<int>(std::floor(max_y / res))};
}

std::optional<OccupancyGrid::CellBox> OccupancyGrid::GrownBox(const CellBox& needed) const {
  auto cells = [](const CellBox& b) {
    return static_cast<double>(b.max_x - b.min_x + 1) * static_cast<double>(b.max_y - b.min_y + 1);
  };
  const auto cap = static_cast<double>(options_.max_cells);
  if (width_ == 0) {
    const CellBox padded{needed.min_x - kGrowthCells, needed.min_y - kGrowthCells,
                         needed.max_x + kGrowthCells, needed.max_y + kGrowthCells};
    if (cells(padded) <= cap) return padded;
    return cells(needed) <= cap ? std::optional<CellBox>(needed) : std::nullopt;
  }
  const CellBox current{origin_.x, origin_.y, origin_.x + width_ - 1, origin_.y + height_ - 1};
  const int margin_x = std::max(kGrowthCells, width_ / 2);
  const int margin_y = std::max(kGrowthCells, height_ / 2);
  // Only the sides the scan crosses move.
  const CellBox padded{needed.min_x < current.min_x ? needed.min_x - margin_x : current.min_x,
                       needed.min_y < current.min_y ? needed.min_y - margin_y : current.min_y,
                       needed.max_x > current.max_x ? needed.max_x + margin_x : current.max_x,
                       needed.max_y > current.max_y ? needed.max_y + margin_y : current.max_y};
  if (cells(padded) <= cap) return padded;
  const CellBox tight{std::min(current.min_x, needed.min_x), std::min(current.min_y, needed.min_y),
                      std::max(current.max_x, needed.max_x), std::max(current.max_y, needed.max_y)};
  return cells(tight) <= cap ? std::optional<CellBox>(tight) : std::nullopt;
}

void OccupancyGrid::Resize(const CellBox& box) {
  const int new_width = box.max_x - box.min_x + 1;
  const int new_height = box.max_y - box.min_y + 1;
  std::vector<Cell> cells(static_cast<std::size_t>(new_width) * new_height);
  for (int y = 0; y < height_; ++y) {
    const std::size_t target = static_cast<std::size_t>(y + origin_.y - box.min_y) * new_width +
                               static_cast<std::size_t>(origin_.x - box.min_x);
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(Index(0, y)), width_,
                cells.begin() + static_cast<std::ptrdiff_t>(target));
  }
  cells_ = std::move(cells);
  origin_ = {box.min_x, box.min_y};
  width_ = new_width;
  height_ = new_height;
}

Result<Valid> OccupancyGrid::CanInsert(const LaserScan& scan, const Pose2& sensor_pose) const {
  if (options_.region) return Valid{};
  const std::optional<CellBox> needed = ScanCells(scan, sensor_pose);
  if (!needed || !GrownBox(*needed)) {
    return InputError{"ranges", "the map would exceed its cap of " +
                                    std::to_string(options_.max_cells) + " cells"};
  }
  return Valid{};
}

Result<Valid> OccupancyGrid::Insert(const LaserScan& scan, const Pose2& sensor_pose) {
  if (!options_.region) {
    const std::optional<CellBox> needed = ScanCells(scan, sensor_pose);
    const std::optional<CellBox> grown = needed ? GrownBox(*needed) : std::nullopt;
    if (!grown) return CanInsert(scan, sensor_pose);
    if (grown->min_x != origin_.x || grown->min_y != origin_.y ||
        grown->max_x - grown->min_x + 1 != width_ || grown->max_y - grown->min_y + 1 != height_) {
      Resize(*grown);
    }
  }
  if (width_ == 0 || height_ == 0) return Valid{};
  if (++scan_count_ == 0) {
    // 2^32 scans later the stamps wrap: forget them rather than skip a cell.
    for (Cell& cell : cells_) cell.last_scan = 0;
    scan_count_ = 1;
  }
  const double res = options_.resolution_m;
  const float hit = static_cast<float>(options_.hit_log_odds);
  const float miss = static_cast<float>(options_.miss_log_odds);
  const float lowest = static_cast<float>(options_.min_log_odds);
  const float highest = static_cast<float>(options_.max_log_odds);
  // Local cell units: the sensor and every beam end.
  const double sx = sensor_pose.x / res - origin_.x, sy = sensor_pose.y / res - origin_.y;
  const double c = std::cos(sensor_pose.theta) / res, s = std::sin(sensor_pose.theta) / res;
  endpoints_.clear();
  std::size_t hits = 0;
  // Returns first, then clearing beams: the first `hits` endpoints are hits.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const bool is_return = scan.IsReturn(scan.ranges[i]);
      if (is_return != (pass == 0)) continue;
      const std::optional<double> range =
          is_return ? scan.ranges[i] + options_.hit_depth_m : NoReturnRange(scan, i);
      if (!range) continue;
      const double angle = scan.BeamAngle(i);
      const double bx = *range * std::cos(angle), by = *range * std::sin(angle);
      endpoints_.emplace_back(sx + c * bx - s * by, sy + s * bx + c * by);
    }
    if (pass == 0) hits = endpoints_.size();
  }
  const double width = width_, height = height_;
  for (std::size_t i = 0; i < hits; ++i) {
    const Point2& e = endpoints_[i];
    if (e.x() < 0.0 || e.y() < 0.0 || e.x() >= width || e.y() >= height) continue;
    Cell& cell = cells_[Index(static_cast<int>(e.x()), static_cast<int>(e.y()))];
    if (cell.last_scan == scan_count_) continue;
    cell.last_scan = scan_count_;
    cell.log_odds = std::isnan(cell.log_odds) ? hit : std::min(cell.log_odds + hit, highest);
  }
  for (const Point2& e : endpoints_) {
    double x0 = sx, y0 = sy, x1 = e.x(), y1 = e.y();
    bool end_clipped = false;
    if (!ClipSegment(width, height, x0, y0, x1, y1, end_clipped)) continue;
    TraceCells(x0, y0, x1, y1, [&](int x, int y) {
      Cell& cell = cells_[Index(x, y)];
      if (cell.last_scan == scan_count_) return;
      cell.last_scan = scan_count_;
      cell.log_odds = std::isnan(cell.log_odds) ? miss : std::max(cell.log_odds + miss, lowest);
    });
  }
  return Valid{};
}

std::vector<float> OccupancyGrid::LogOddsValues() const {
  std::vector<float> values(cells_.size());
  std::transform(cells_.begin(), cells_.end(), values.begin(),
                 [](const Cell& cell) { return cell.log_odds; });
  return values;
}

std::vector<float> OccupancyGrid::Probabilities() const {
  std::vector<float> values(cells_.size());
  std::transform(cells_.begin(), cells_.end(), values.begin(), [](const Cell& cell) {
    return std::isnan(cell.log_odds) ? cell.log_odds
                                     : static_cast<float>(ProbabilityFromLogOdds(cell.log_odds));
  });
  return values;
}

std::vector<std::int8_t> OccupancyGrid::RosValues() const {
  std::vector<std::int8_t> values(cells_.size());
  std::transform(cells_.begin(), cells_.end(), values.begin(), [](const Cell& cell) {
    if (std::isnan(cell.log_odds)) return std::int8_t{-1};
    return static_cast<std::int8_t>(std::lround(100.0 * ProbabilityFromLogOdds(cell.log_odds)));
  });
  return values;
}

double OccupancyGrid::FreeAreaM2() const {
  const auto free_below = static_cast<float>(LogOddsFromProbability(options_.free_threshold));
  const auto count = std::count_if(cells_.begin(), cells_.end(),
                                   [&](const Cell& cell) { return cell.log_odds < free_below; });
  return static_cast<double>(count) * options_.resolution_m * options_.resolution_m;
}

std::size_t OccupancyGrid::ObservedCells() const {
  return static_cast<std::size_t>(std::count_if(
      cells_.begin(), cells_.end(), [](const Cell& cell) { return !std::isnan(cell.log_odds); }));
}

}  // namespace sceam
