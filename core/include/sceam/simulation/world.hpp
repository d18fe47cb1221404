#pragma once

// The ground truth a simulated robot lives in: the free space of a floor plan (walls are
// its boundary, holes are pillars and furniture), the rooms for scoring, and the indices
// the sensors and the body query. The robot never sees this object; only the LIDAR and the
// drive do.

#include "sceam/geometry/polygon.hpp"
#include "sceam/geometry/polygon_containment.hpp"
#include "sceam/geometry/pose2.hpp"
#include "sceam/simulation/room_map.hpp"
#include "sceam/simulation/wall_index.hpp"

namespace sceam {

class World {
 public:
  explicit World(MultiPolygon free_space, RoomMap rooms = {});

  const MultiPolygon& free_space() const { return free_space_; }
  const WallIndex& walls() const { return walls_; }
  const RoomMap& rooms() const { return rooms_; }

  bool IsFree(const Point2& point) const { return containment_.Contains(point); }
  // Whether a disc of radius_m centred at `point` lies wholly in free space.
  bool Fits(const Point2& point, double radius_m) const;

  // A reproducible start: the lattice point of the largest part with the most clearance
  // (up to 1.5 m, enough to turn and scan), the one nearest the part's box centre among
  // equals, facing +x. Every strategy starts from the same place on the same plan.
  Pose2 DefaultStart(double lattice_m = 0.2) const;

 private:
  MultiPolygon free_space_;
  RoomMap rooms_;
  WallIndex walls_;
  PolygonContainment containment_;
};

}  // namespace sceam
