#pragma once

// Synthetic houses, because real plans are scarce: rectangular rooms from a binary space
// partition (PartitionRooms), optionally a corridor across the house that rooms open onto,
// 0.2 m walls, one door (0.8–1.2 m) per edge of a random spanning tree of the rooms'
// adjacency plus a few that close loops (walls between loops become holes), and optional
// square pillars inside large rooms. The reference generator
// (../shared/anchors/python_ref/make_house.py) is followed where it applies; the footprint
// here grows with the number of rooms so that `rooms` is met. Same options, same house.

#include <cstdint>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

struct HouseOptions {
  int rooms = 10;  // rooms besides the corridor
  std::uint64_t seed = 0;
  double room_area_min_m2 = 16.0;  // the footprint is rooms x U(min, max) m^2
  double room_area_max_m2 = 26.0;
  double min_room_side_m = 2.5;
  double wall_m = 0.2;
  double door_min_m = 0.8;
  double door_max_m = 1.2;
  double door_margin_m = 0.3;  // from the ends of a wall
  int extra_doors_max = 2;     // loops beyond the spanning tree: 0..this many
  bool corridor = true;        // for houses of 4 rooms or more
  double corridor_min_m = 1.2;
  double corridor_max_m = 1.6;
  int pillars = 0;  // up to this many, in rooms of 16 m^2 or more
};

struct HouseDoor {
  int room_a = 0;
  int room_b = 0;
  bool vertical = false;  // in a wall along x = coordinate
  double coordinate = 0.0;
  double start = 0.0;  // along the wall
  double width_m = 0.0;
};

struct GeneratedHouse {
  MultiPolygon free_space;         // one polygon: rooms and doors united, pillars as holes
  std::vector<BoundingBox> rooms;  // wall centre lines; the corridor is one of them
  int corridor_room = -1;
  std::vector<HouseDoor> doors;
  std::vector<BoundingBox> pillars;
  Point2 footprint{0.0, 0.0};
};

GeneratedHouse GenerateHouse(const HouseOptions& options);

}  // namespace sceam
