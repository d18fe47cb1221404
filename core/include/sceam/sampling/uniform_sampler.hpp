#pragma once

#include <cstdint>
#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

// `count` points drawn uniformly inside the plan (holes excluded) by rejection in its
// bounding box. The generator is a seeded mt19937_64 turned into doubles by hand, so the
// same seed gives the same points with every standard library.
std::vector<Point2> SampleUniformInside(const MultiPolygon& polygons, int count,
                                        std::uint64_t seed);

}  // namespace sceam
