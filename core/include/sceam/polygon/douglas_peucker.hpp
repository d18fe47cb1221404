#pragma once

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Ramer–Douglas–Peucker simplification (Douglas & Peucker 1973) of a closed ring, as the
// method's reference does it: the ring is cut at its first vertex, both ends stay, and a
// vertex survives when it lies farther than tolerance_m from the chord of its span
// (point-to-segment distance; point-to-point for a degenerate chord).
Ring SimplifyRing(const Ring& ring, double tolerance_m);

// Simplifies every ring; rings left with fewer than 3 vertices are dropped (a dropped
// outer ring drops its polygon).
MultiPolygon SimplifyPolygons(const MultiPolygon& polygons, double tolerance_m);

}  // namespace sceam
