#pragma once

#include "sceam/gp/mesh.hpp"
#include "sceam/peaks/peak_local_max.hpp"

namespace sceam {

// A room longer than it is wide has no summit but a ridge of equal depth along its middle,
// and the GP's small residuals put the highest cell anywhere along it: two maps of one room
// gave peaks 1-2.5 m apart. The peak is moved to the most central cell of its plateau: of
// the interior cells connected (8-neighbours) to the peak no more than tolerance_m below
// it, the one nearest their centroid (on the plateau even when it bends, as in an L-shaped
// room). A tolerance well below the prominence rule's threshold keeps two rooms' plateaus
// apart: joining them would need a saddle that close to both summits.
MeshCell CentreOfPlateau(const MeshValues& depth, const MeshMask& inside, const MeshCell& peak,
                         double tolerance_m);

}  // namespace sceam
