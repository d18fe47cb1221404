#pragma once

#include <optional>

#include "sceam/tsp/ant_colony_options.hpp"
#include "sceam/tsp/open_path.hpp"

namespace sceam {

struct GoalOrderOptions {
  // Held–Karp up to this many goals (2^12 · 12² steps: well under a millisecond).
  int exact_max_goals = 12;
  AntColonyOptions ant_colony;
};

enum class OrderMethod { kTrivial, kHeldKarp, kAntColony };

struct OrderResult {
  OpenPath path;
  OrderMethod method = OrderMethod::kTrivial;
  bool proven_optimal = false;
  int iterations = 0;             // ant-colony iterations run
  bool budget_exhausted = false;  // the ant colony used its whole budget
};

// The order in which to visit goals from the robot (node 0): exact for up to
// exact_max_goals goals, beyond that the ant colony followed by 2-opt, never worse than
// the nearest-neighbour path with 2-opt (kept as the incumbent). `iteration_budget`
// overrides the colony's iteration count.
OrderResult SolveOpenPath(const Eigen::MatrixXd& distances, const GoalOrderOptions& options,
                          std::optional<int> iteration_budget = std::nullopt);

}  // namespace sceam
