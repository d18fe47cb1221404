#include "sceam/tsp/open_path_solver.hpp"

#include <algorithm>

#include "sceam/tsp/ant_colony.hpp"
#include "sceam/tsp/held_karp.hpp"
#include "sceam/tsp/local_search.hpp"

namespace sceam {

OrderResult SolveOpenPath(const Eigen::MatrixXd& distances, const GoalOrderOptions& options,
                          std::optional<int> iteration_budget) {
  OrderResult result;
  const int goals = static_cast<int>(distances.rows()) - 1;
  if (goals <= 1) {
    result.path = NearestNeighbourOpenPath(distances);
    result.proven_optimal = true;
    return result;
  }
  if (goals <= std::min(options.exact_max_goals, kHeldKarpMaxGoals)) {
    result.path = HeldKarpOpenPath(distances);
    result.method = OrderMethod::kHeldKarp;
    result.proven_optimal = true;
    return result;
  }
  OpenPath incumbent = NearestNeighbourOpenPath(distances);
  TwoOpt(distances, incumbent);
  AntColony colony(options.ant_colony);
  AntColonyResult colony_result =
      colony.Solve(distances, iteration_budget.value_or(options.ant_colony.iterations));
  result.method = OrderMethod::kAntColony;
  result.iterations = colony_result.iterations;
  result.budget_exhausted = colony_result.budget_exhausted;
  result.path = colony_result.best.length <= incumbent.length ? std::move(colony_result.best)
                                                              : std::move(incumbent);
  return result;
}

}  // namespace sceam
