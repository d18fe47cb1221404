#pragma once

// The share of a path that runs over ground it covered before: the path is resampled every
// spacing_m, and a sample repeats when an earlier sample lies within radius_m of it and
// more than 2 radius_m of travel back (the path's own last stretch is always near). A
// spatial hash of the old samples makes this linear in the path length.

#include <vector>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

struct PathRepetitionOptions {
  double radius_m = 0.5;
  double spacing_m = 0.1;
};

// Between 0 (never back on old ground) and 1.
double PathRepetition(const std::vector<Point2>& path, const PathRepetitionOptions& options = {});

// The path resampled every spacing_m of arc length, first and last points kept.
std::vector<Point2> ResamplePath(const std::vector<Point2>& path, double spacing_m);

}  // namespace sceam
