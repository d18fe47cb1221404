#pragma once

#include "sceam/tsp/open_path.hpp"

namespace sceam {

// The nearest-neighbour open path from node 0 (ties to the lower index): the baseline
// every other order must beat, and the ant colony's initial pheromone scale.
OpenPath NearestNeighbourOpenPath(const Eigen::MatrixXd& distances);

// 2-opt (Croes 1958) on an open path with a fixed start: reverses the stretch between two
// edges while that shortens the path, first improvement, until no reversal helps. The
// last stretch may be reversed too (the path has no closing edge to reconnect).
// Returns whether the path changed; updates its length.
bool TwoOpt(const Eigen::MatrixXd& distances, OpenPath& path);

}  // namespace sceam
