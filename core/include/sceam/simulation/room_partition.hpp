#pragma once

// The room layout of a generated house, as in the reference generator
// (../shared/anchors/python_ref/make_house.py): a binary space partition of a rectangle
// into rooms (the largest splittable room is cut across its longer side at 35–65 %, on a
// 0.1 m grid, no side below the minimum), and the walls two rooms share, long enough for
// a door.

#include <vector>

#include "sceam/geometry/polygon.hpp"
#include "sceam/simulation/seeded_uniform.hpp"

namespace sceam {

struct SharedWall {
  int room_a = 0;
  int room_b = 0;
  bool vertical = false;  // along x = coordinate (else y = coordinate)
  double coordinate = 0.0;
  double low = 0.0;  // the shared span along the wall
  double high = 0.0;
};

// Splits `area` into up to `rooms` boxes (fewer when no box can be split any more).
std::vector<BoundingBox> PartitionRooms(const BoundingBox& area, int rooms, double min_side_m,
                                        SeededUniform& random);

// Walls shared by two boxes over at least min_span_m.
std::vector<SharedWall> SharedWalls(const std::vector<BoundingBox>& rooms, double min_span_m);

// Rounds to the layout's 0.1 m grid.
double QuantizeLayout(double value);

}  // namespace sceam
