#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sceam/frontier/frontier.hpp"

namespace sceam {

// Wavefront frontier detection (Keidar & Kaminka 2012, after Yamauchi 1997): a
// breadth-first search over open cells (4-connected) from the robot visits only the part
// of the map the robot can reach; among those cells, the ones with an unknown
// 4-neighbour (cells beyond the grid's edge count as unknown) are frontier cells, grouped
// 8-connected into frontiers as explore_lite groups them. Unlike explore_lite, which
// marks the unknown side of the boundary, the open side is marked, so that every goal
// lies on observed space and a planner can reach it. Frontiers shorter than
// min_frontier_size_m are dropped. Order: as the search from the robot met them.
class WavefrontFrontierDetector {
 public:
  explicit WavefrontFrontierDetector(const FrontierDetectionOptions& options) : options_(options) {}

  std::vector<Frontier> Detect(const PlanningGrid& grid, const Point2& robot);

  // The open cells the last Detect reached from the robot (1), row-major.
  const std::vector<std::uint8_t>& reached() const { return reached_; }

 private:
  std::optional<GridCoord> StartCell(const PlanningGrid& grid, const Point2& robot) const;
  bool IsFrontierCell(const PlanningGrid& grid, int x, int y) const;
  Frontier Grow(const PlanningGrid& grid, std::size_t seed, const Point2& robot);

  FrontierDetectionOptions options_;
  std::vector<std::uint8_t> reached_;
  std::vector<std::uint8_t> grouped_;
  std::vector<int> queue_;
  std::vector<int> group_queue_;
};

}  // namespace sceam
