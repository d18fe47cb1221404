#pragma once

#include "sceam/tsp/open_path.hpp"

namespace sceam {

// Above this many goals the table (2^n · n entries) outgrows what a decision may spend.
inline constexpr int kHeldKarpMaxGoals = 16;

// The shortest open path from node 0 through every other node, exactly, by Held & Karp's
// dynamic programme (1962): best[S][j] = the shortest path from 0 through the goal set S
// ending at j ∈ S, O(2^n n^2) time for n goals. Ties go to the lower node index.
// Requires at most kHeldKarpMaxGoals goals.
OpenPath HeldKarpOpenPath(const Eigen::MatrixXd& distances);

}  // namespace sceam
