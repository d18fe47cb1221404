#pragma once

#include <vector>

#include "sceam/gp/mesh.hpp"
#include "sceam/peaks/peak_local_max.hpp"

namespace sceam {

// Fills what the peaks do not see. A room whose depth ridge runs on into a bigger room
// (an L-shaped plan's arm, a corridor that opens into a hall) has no summit of its own,
// so no prominence threshold finds it. Cells count as seen when a straight line of
// interior cells joins them to a peak no farther than radius_m. While some interior
// cell at least min_depth_m deep is unseen, the deepest such cell, moved uphill until
// it reaches the room's ridge, becomes another peak. Returns `peaks` with the additions after them.
std::vector<MeshCell> AddCoveragePeaks(const MeshValues& depth, const MeshMask& inside,
                                       const MeshGrid& grid, std::vector<MeshCell> peaks,
                                       double radius_m, double min_depth_m);

}  // namespace sceam
