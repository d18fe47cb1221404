#pragma once

// The scan matcher's memory: keyframe points and their surface normals, thinned to one
// point per cell of spacing_m, the first to arrive keeping its cell (as MRPT's points map
// keeps its first observation), so that a revisit snaps back to the first map of a place.
// Points are bucketed in square tiles so that the neighbourhood of a pose is gathered
// without touching the rest of the map. Insertion is O(points of the keyframe).

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

class PointMap {
 public:
  explicit PointMap(double spacing_m = 0.05, double tile_m = 4.0);

  // Adds the points whose cells are still empty; returns how many were added.
  std::size_t Insert(const std::vector<Point2>& points, const std::vector<Point2>& normals);

  // Appends every point within radius_m of centre (by tile, so a little more) to the
  // outputs.
  void Gather(const Point2& centre, double radius_m, std::vector<Point2>& points,
              std::vector<Point2>& normals) const;

  std::size_t size() const { return points_.size(); }
  const std::vector<Point2>& points() const { return points_; }
  const std::vector<Point2>& normals() const { return normals_; }

 private:
  static std::uint64_t Key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^
           static_cast<std::uint64_t>(static_cast<std::uint32_t>(y));
  }

  double spacing_m_;
  double tile_m_;
  std::unordered_map<std::uint64_t, std::uint32_t> cells_;  // cell -> point index
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> tiles_;
  std::vector<Point2> points_;
  std::vector<Point2> normals_;
};

}  // namespace sceam
