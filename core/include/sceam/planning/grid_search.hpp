#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sceam/planning/traversability_grid.hpp"

namespace sceam {

// A shortest path over traversable cells: flat cell indices from start to goal.
struct GridPath {
  std::vector<int> cells;
  double length_m = 0.0;
};

// Shortest paths on a TraversabilityGrid, 8-connected: straight steps cost one cell,
// diagonal steps 99/70 of a cell (√2 to 0.005 %). A diagonal step is allowed when both
// straight cells beside it are traversable, so that no path cuts an obstacle's corner, and
// also when neither is traversable nor occupied (both inflation or unknown): a passage at
// 45° narrowed to one cell of clearance (a corridor beside a table leg) is a staircase of
// cells touching at corners, which no path could climb otherwise. Both ends of such a step
// keep the robot's clearance and its middle loses at most half a diagonal; with one
// straight cell open the path goes through it instead. Costs are integers (70 per cell),
// so the priority queue is a ring of buckets (Dial 1969) instead of a heap, and lengths
// from different searches compare exactly. Dijkstra (1959) answers one-to-many questions
// (geodesic distances); A* (Hart, Nilsson & Raphael 1968) with the octile heuristic, exact
// on an empty grid and so consistent, answers one-to-one. Buffers are kept between
// searches (stamped, not cleared), so one GridSearch should serve every search of a
// decision.
class GridSearch {
 public:
  static constexpr std::uint32_t kStraightCost = 70;
  static constexpr std::uint32_t kDiagonalCost = 99;

  explicit GridSearch(const TraversabilityGrid& grid);

  // Settles cells in order of distance from `source` and stops once every target is
  // settled; with no targets, floods all of the source's component.
  void Dijkstra(int source, std::span<const int> targets = {});
  // Metres from the last search's source to a cell it settled; +inf for any other cell.
  double Distance(int index) const;
  // The path from the last search's source to a cell it settled.
  std::optional<GridPath> PathTo(int index) const;

  std::optional<GridPath> AStar(int start, int goal);

  // Cells settled by the last search: its cost, for benchmarks.
  std::size_t settled_count() const { return settled_count_; }

 private:
  // Per-cell flags, valid while the cell's stamp is the current search's.
  static constexpr std::uint32_t kSeen = 1, kClosed = 2, kTarget = 4;
  static constexpr std::uint32_t kFlagBits = 3;
  // More than the largest key step of A* (a diagonal step plus the heuristic's change).
  static constexpr std::size_t kBuckets = 256;

  bool Has(int cell, std::uint32_t flag) const {
    return (state_[cell] >> kFlagBits) == stamp_ && (state_[cell] & flag);
  }
  void Set(int cell, std::uint32_t flag);
  void Reset(int source, std::uint32_t key);
  template <typename Heuristic, typename Done>
  void Run(Heuristic&& heuristic, Done&& done);

  const TraversabilityGrid& grid_;
  std::vector<std::uint32_t> cost_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> state_;  // stamp << kFlagBits | flags
  std::array<std::vector<int>, kBuckets> buckets_;
  std::uint32_t cursor_ = 0;  // the key of the bucket being emptied
  std::size_t queued_ = 0;
  std::uint32_t stamp_ = 0;
  std::size_t settled_count_ = 0;
};

}  // namespace sceam
