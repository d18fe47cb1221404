#pragma once

#include <vector>

#include "sceam/gp/mesh.hpp"
#include "sceam/peaks/peak_local_max.hpp"

namespace sceam {

struct ProminentPeak {
  MeshCell cell;
  double height = 0.0;
  double prominence = 0.0;  // height above the highest saddle to a higher peak
};

// Peaks by topographic prominence over the cells where `mask` is true (8-connected):
// cells are flooded from the highest down with a union–find, and when two flooded
// regions meet at a saddle the lower one's peak gets prominence = its height − the
// saddle's. The highest peak of each connected region is as prominent as it is high
// above the region's lowest cell. A room's centre stands above its doorway by about the
// room's half-width minus the door's, which a fixed window spacing cannot express.
// Returns the peaks with prominence ≥ min_prominence and height ≥ min_height, highest
// first (ties in row-major order).
std::vector<ProminentPeak> ProminentPeaks(const MeshValues& heights, const MeshMask& mask,
                                          double min_prominence, double min_height);

}  // namespace sceam
