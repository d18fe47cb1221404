#pragma once

// Boolean and offset operations on polygons with holes. Implemented with Clipper
// (integer coordinates, 1e-5 m resolution) behind this plain interface, so no other file
// sees Clipper's headers. Outputs are oriented (outer CCW, holes CW) and free of
// self-intersections.

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// Grows (distance_m > 0) or shrinks (< 0) every part by distance_m with round joins,
// as Shapely's buffer does (16 segments per quarter circle). Holes grow when parts shrink.
MultiPolygon Buffer(const MultiPolygon& polygons, double distance_m);

// Union of two sets of polygons (either may be empty).
MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b);

// Resolves self-touching and overlapping rings into valid polygons (non-zero fill rule).
MultiPolygon Normalize(const MultiPolygon& polygons);

}  // namespace sceam
