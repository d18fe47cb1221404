#pragma once

// Log-odds occupancy grid (Moravec & Elfes 1985; the inverse sensor model of Thrun,
// Burgard & Fox, "Probabilistic Robotics", ch. 9): each scan adds hit_log_odds to the cell
// of every return and miss_log_odds to every cell a beam crosses before it, at most once
// per cell and scan (a hit wins), clamped so that the map stays able to change its mind.
//
// Conventions: square cells of resolution_m; global cell (i, j) covers
// [i * res, (i + 1) * res) x [j * res, (j + 1) * res) of the map frame, so cell indices do
// not move when the grid grows. Local index (0, 0) is the lower-left cell; rows go up.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "sceam/common/result.hpp"
#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/scan/laser_scan.hpp"
#include "sceam/scan/scan_validation.hpp"

namespace sceam {

struct OccupancyGridOptions {
  double resolution_m = 0.05;
  double hit_log_odds = 0.85;   // p = 0.70
  double miss_log_odds = -0.4;  // p = 0.40
  double min_log_odds = -2.0;   // p = 0.12
  double max_log_odds = 3.5;    // p = 0.97
  // A return lies on the obstacle's face; the occupied space is behind it. The hit goes
  // this far beyond the measured range, so that range noise in front of a face that
  // lies on a cell boundary does not mark the free cell before it (a simulated house
  // lost 3 % of its free area that way, walls on a 5 cm lattice being common).
  double hit_depth_m = 0.02;
  // A no-return beam clears the cells up to range_max (off: glass and open doors at 80 m
  // would wipe real walls).
  bool no_return_clears = false;
  // Without no_return_clears, a no-return beam whose neighbours on both sides returned
  // nothing either clears this far (cartographer's missing_data_ray_length): a fan of
  // them looks through a door into a hall deeper than the range, which otherwise stays
  // unknown beyond the wedges its side walls return. A lone dropout clears nothing.
  // Off (0) by default: at 5 m it opened such a hall on ipa office_g (SCEAM seed 3
  // 90.3 -> 99.9 %), but on ipa office_a nearest frontier's path grew in 5 of 6 seeds
  // (median 365 -> 1,397 m) and SCEAM's in 1 (435 -> 1,095 m).
  double no_return_clear_m = 0.0;
  std::size_t max_cells = 16'000'000;  // 200 m x 200 m at 5 cm, 128 MB
  // A fixed extent instead of growth; rays are clipped to it.
  std::optional<BoundingBox> region;
  // map_server's thresholds, used by every export and by FreeAreaM2.
  double occupied_threshold = 0.65;
  double free_threshold = 0.196;
};

struct CellIndex {
  int x = 0;
  int y = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

class OccupancyGrid {
 public:
  explicit OccupancyGrid(const OccupancyGridOptions& options = {});

  // Updates the grid with a scan taken from sensor_pose (the laser's pose in the map
  // frame). Grows the grid to hold the scan; fails, changing nothing, when that would
  // exceed max_cells.
  Result<Valid> Insert(const LaserScan& scan, const Pose2& sensor_pose);
  // Whether Insert would succeed.
  Result<Valid> CanInsert(const LaserScan& scan, const Pose2& sensor_pose) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return options_.resolution_m; }
  const OccupancyGridOptions& options() const { return options_; }
  // Global index of the lower-left cell, and the map-frame corner of that cell.
  CellIndex origin() const { return origin_; }
  Point2 OriginM() const;
  BoundingBox Extent() const;

  CellIndex CellAt(const Point2& point) const;
  Point2 CellCenter(const CellIndex& cell) const;
  bool Contains(const CellIndex& cell) const;
  // NaN for unknown cells and cells outside the grid.
  float LogOdds(const CellIndex& cell) const;
  std::optional<double> Probability(const CellIndex& cell) const;

  // Row-major from the lower-left cell; NaN marks unknown cells.
  std::vector<float> LogOddsValues() const;
  std::vector<float> Probabilities() const;
  // nav_msgs/OccupancyGrid data: -1 unknown, else round(100 p).
  std::vector<std::int8_t> RosValues() const;

  double FreeAreaM2() const;
  std::size_t ObservedCells() const;

 private:
  struct Cell {
    float log_odds = std::numeric_limits<float>::quiet_NaN();
    std::uint32_t last_scan = 0;  // the scan that last updated this cell
  };
  struct CellBox {
    int min_x, min_y, max_x, max_y;  // inclusive global indices
  };

  // How far no-return beam i clears, or nullopt when it clears nothing.
  std::optional<double> NoReturnRange(const LaserScan& scan, std::size_t i) const;
  std::optional<CellBox> ScanCells(const LaserScan& scan, const Pose2& sensor_pose) const;
  std::optional<CellBox> GrownBox(const CellBox& needed) const;
  void Resize(const CellBox& box);
  std::size_t Index(int local_x, int local_y) const {
    return static_cast<std::size_t>(local_y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(local_x);
  }

  OccupancyGridOptions options_;
  CellIndex origin_;
  int width_ = 0;
  int height_ = 0;
  std::vector<Cell> cells_;
  std::uint32_t scan_count_ = 0;
  std::vector<Point2> endpoints_;  // reused across scans: cell units, local
};

// log(p / (1 - p)) and its inverse.
double LogOddsFromProbability(double probability);
double ProbabilityFromLogOdds(double log_odds);

}  // namespace sceam
