#pragma once

// Small worlds built in code for the simulation tests.

#include "sceam/geometry/polygon.hpp"

namespace sceam::testing {

// Two 4 m x 4 m rooms side by side, a 0.2 m wall between them with a door of door_m
// centred on it: room A is [0, 4] x [0, 4], room B [4.2, 8.2] x [0, 4].
inline MultiPolygon TwoRoomPlan(double door_m = 1.0) {
  const double low = 2.0 - door_m / 2.0, high = 2.0 + door_m / 2.0;
  return {{{{0, 0},
            {4, 0},
            {4, low},
            {4.2, low},
            {4.2, 0},
            {8.2, 0},
            {8.2, 4},
            {4.2, 4},
            {4.2, high},
            {4, high},
            {4, 4},
            {0, 4}},
           {}}};
}

inline std::vector<BoundingBox> TwoRoomBoxes() {
  return {{{-0.1, -0.1}, {4.1, 4.1}}, {{4.1, -0.1}, {8.3, 4.1}}};
}

// An axis-aligned square room [0, side]^2.
inline MultiPolygon SquareRoom(double side) {
  return {{{{0, 0}, {side, 0}, {side, side}, {0, side}}, {}}};
}

}  // namespace sceam::testing
