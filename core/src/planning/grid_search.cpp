#include "sceam/planning/grid_search.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace sceam {

GridSearch::GridSearch(const TraversabilityGrid& grid)
    : grid_(grid),
      cost_(grid.padded_size()),
      parent_(grid.padded_size()),
      state_(grid.padded_size(), 0) {}

void GridSearch::Set(int cell, std::uint32_t flag) {
  if ((state_[cell] >> kFlagBits) != stamp_) state_[cell] = stamp_ << kFlagBits;
  state_[cell] |= flag;
}

void GridSearch::Reset(int source, std::uint32_t key) {
  if (++stamp_ >= (1u << (32 - kFlagBits))) {  // wrapped: old stamps could collide
    std::fill(state_.begin(), state_.end(), 0u);
    stamp_ = 1;
  }
  for (std::vector<int>& bucket : buckets_) bucket.clear();
  queued_ = 0;
  settled_count_ = 0;
  Set(source, kSeen);
  cost_[source] = 0;
  parent_[source] = -1;
  cursor_ = key;
  buckets_[key % kBuckets].push_back(source);
  ++queued_;
}

template <typename Heuristic, typename Done>
void GridSearch::Run(Heuristic&& heuristic, Done&& done) {
  const std::array<int, 8>& offsets = grid_.neighbour_offsets();
  // Each diagonal step's two straight neighbours, as indices into `offsets`.
  static constexpr int kBeside[4][2] = {{0, 2}, {1, 2}, {0, 3}, {1, 3}};
  auto relax = [&](int from, int to, std::uint32_t cost) {
    if (Has(to, kClosed) || (Has(to, kSeen) && cost_[to] <= cost)) return;
    Set(to, kSeen);
    cost_[to] = cost;
    parent_[to] = from;
    buckets_[(cost + heuristic(to)) % kBuckets].push_back(to);
    ++queued_;
  };
  while (queued_ > 0) {
    std::vector<int>* bucket = &buckets_[cursor_ % kBuckets];
    while (bucket->empty()) bucket = &buckets_[++cursor_ % kBuckets];
    const int cell = bucket->back();
    bucket->pop_back();
    --queued_;
    if (Has(cell, kClosed)) continue;  // a stale entry: the cell was reached more cheaply
    Set(cell, kClosed);
    ++settled_count_;
    if (done(cell)) return;
    const std::uint32_t cost = cost_[cell];
    bool open[4];
    for (int k = 0; k < 4; ++k) {
      const int next = cell + offsets[k];
      open[k] = grid_.IsTraversable(next);
      if (open[k]) relax(cell, next, cost + kStraightCost);
    }
    for (int k = 0; k < 4; ++k) {
      const int next = cell + offsets[4 + k];
      const int first = kBeside[k][0], second = kBeside[k][1];
      const bool allowed =
          (open[first] && open[second]) ||
          (!open[first] && !open[second] && !grid_.IsOccupied(cell + offsets[first]) &&
           !grid_.IsOccupied(cell + offsets[second]));
      if (allowed && grid_.IsTraversable(next)) relax(cell, next, cost + kDiagonalCost);
    }
  }
}

void GridSearch::Dijkstra(int source, std::span<const int> targets) {
  Reset(source, 0);
  int remaining = 0;
  for (int target : targets) {
    if (!Has(target, kTarget)) ++remaining;
    Set(target, kTarget);
  }
  Run([](int) { return 0u; }, [&](int cell) { return Has(cell, kTarget) && --remaining == 0; });
}

double GridSearch::Distance(int index) const {
  if (!Has(index, kClosed)) return std::numeric_limits<double>::infinity();
  return cost_[index] * grid_.resolution() / kStraightCost;
}

std::optional<GridPath> GridSearch::AStar(int start, int goal) {
  const GridCoord to = grid_.Coord(goal);
  auto octile = [&](int cell) {
    const GridCoord from = grid_.Coord(cell);
    const auto dx = static_cast<std::uint32_t>(std::abs(from.x - to.x));
    const auto dy = static_cast<std::uint32_t>(std::abs(from.y - to.y));
    return kStraightCost * std::max(dx, dy) + (kDiagonalCost - kStraightCost) * std::min(dx, dy);
  };
  Reset(start, octile(start));
  Run(octile, [&](int cell) { return cell == goal; });
  return PathTo(goal);
}

std::optional<GridPath> GridSearch::PathTo(int index) const {
  if (!Has(index, kClosed)) return std::nullopt;
  GridPath path;
  path.length_m = Distance(index);
  for (int cell = index; cell != -1; cell = parent_[cell]) path.cells.push_back(cell);
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

}  // namespace sceam
