#include "sceam/tsp/ant_colony.hpp"

#include <algorithm>
#include <cmath>

#include "sceam/tsp/local_search.hpp"

namespace sceam {

void AntColony::Reweight(int i, int j) {
  const double tau =
      options_.alpha == 1.0 ? pheromone_(i, j) : std::pow(pheromone_(i, j), options_.alpha);
  weight_(i, j) = weight_(j, i) = tau * heuristic_(i, j);
}

std::vector<int> AntColony::BuildPath() {
  candidates_.resize(static_cast<std::size_t>(nodes_ - 1));
  for (int node = 1; node < nodes_; ++node) candidates_[node - 1] = node;
  std::vector<int> order;
  order.reserve(candidates_.size());
  int current = 0;
  while (!candidates_.empty()) {
    std::size_t pick = 0;
    const bool exploit =
        options_.variant == AntColonyVariant::kColonySystem && Uniform() < options_.exploitation;
    if (exploit) {
      for (std::size_t k = 1; k < candidates_.size(); ++k) {
        if (weight_(current, candidates_[k]) > weight_(current, candidates_[pick])) pick = k;
      }
    } else {
      wheel_.resize(candidates_.size());
      double total = 0.0;
      for (std::size_t k = 0; k < candidates_.size(); ++k) {
        total += weight_(current, candidates_[k]);
        wheel_[k] = total;
      }
      if (total > 0.0 && std::isfinite(total)) {
        const double spin = Uniform() * total;
        pick = static_cast<std::size_t>(std::upper_bound(wheel_.begin(), wheel_.end(), spin) -
                                        wheel_.begin());
        pick = std::min(pick, candidates_.size() - 1);
      } else {  // every weight vanished: fall back to the nearest goal
        for (std::size_t k = 1; k < candidates_.size(); ++k) {
          if ((*distances_)(current, candidates_[k]) < (*distances_)(current, candidates_[pick]))
            pick = k;
        }
      }
    }
    const int next = candidates_[pick];
    candidates_.erase(candidates_.begin() + static_cast<std::ptrdiff_t>(pick));
    if (options_.variant == AntColonyVariant::kColonySystem) {
      const double tau = (1.0 - options_.local_evaporation) * pheromone_(current, next) +
                         options_.local_evaporation * initial_pheromone_;
      pheromone_(current, next) = pheromone_(next, current) = tau;
      Reweight(current, next);
    }
    order.push_back(next);
    current = next;
  }
  return order;
}

void AntColony::Deposit(const std::vector<int>& order, double amount) {
  int previous = 0;
  for (int node : order) {
    pheromone_(previous, node) += amount;
    pheromone_(node, previous) = pheromone_(previous, node);
    previous = node;
  }
}

void AntColony::ClampToMaxMin(double best_length) {
  const int goals = nodes_ - 1;
  const double tau_max = 1.0 / (options_.rho * best_length);
  const double root = std::pow(options_.max_min_best_chance, 1.0 / goals);
  const double choices = std::max(1.0, goals / 2.0 - 1.0);
  const double tau_min = std::min(tau_max, tau_max * (1.0 - root) / (choices * root));
  pheromone_ = pheromone_.cwiseMax(tau_min).cwiseMin(tau_max);
}

AntColonyResult AntColony::Solve(const Eigen::MatrixXd& distances, int iteration_budget) {
  AntColonyResult result;
  distances_ = &distances;
  nodes_ = static_cast<int>(distances.rows());
  random_.seed(options_.seed);
  if (nodes_ <= 2 || iteration_budget <= 0) {
    result.best = NearestNeighbourOpenPath(distances);
    return result;
  }
  heuristic_.resize(nodes_, nodes_);
  for (int i = 0; i < nodes_; ++i) {
    for (int j = 0; j < nodes_; ++j) {
      heuristic_(i, j) =
          i == j ? 0.0 : std::pow(1.0 / std::max(distances(i, j), 1e-9), options_.beta);
    }
  }
  const double nearest_length = std::max(NearestNeighbourOpenPath(distances).length, 1e-9);
  switch (options_.variant) {
    case AntColonyVariant::kElitist:
      initial_pheromone_ = options_.colony_size / nearest_length;
      break;
    case AntColonyVariant::kColonySystem:
      initial_pheromone_ = 1.0 / ((nodes_ - 1) * nearest_length);
      break;
    case AntColonyVariant::kMaxMin:
      initial_pheromone_ = 1.0 / (options_.rho * nearest_length);
      break;
  }
  pheromone_ = Eigen::MatrixXd::Constant(nodes_, nodes_, initial_pheromone_);
  weight_.resize(nodes_, nodes_);
  auto reweight_all = [&] {
    if (options_.alpha == 1.0) {
      weight_ = pheromone_.cwiseProduct(heuristic_);
    } else {
      weight_ = pheromone_.array().pow(options_.alpha).matrix().cwiseProduct(heuristic_);
    }
  };
  reweight_all();

  int since_improvement = 0;
  std::vector<OpenPath> ants(static_cast<std::size_t>(std::max(options_.colony_size, 1)));
  for (int iteration = 0; iteration < iteration_budget; ++iteration) {
    std::size_t iteration_best = 0;
    for (std::size_t a = 0; a < ants.size(); ++a) {
      ants[a].order = BuildPath();
      ants[a].length = OpenPathLength(distances, ants[a].order);
      if (ants[a].length < ants[iteration_best].length) iteration_best = a;
    }
    if (options_.two_opt_each_iteration) TwoOpt(distances, ants[iteration_best]);
    if (ants[iteration_best].length < result.best.length - 1e-12) {
      result.best = ants[iteration_best];
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    switch (options_.variant) {
      case AntColonyVariant::kElitist:
        pheromone_ *= 1.0 - options_.rho;
        for (const OpenPath& ant : ants) Deposit(ant.order, options_.deposit / ant.length);
        Deposit(result.best.order, options_.elitist_weight * options_.deposit / result.best.length);
        break;
      case AntColonyVariant::kColonySystem: {
        // Global update on the best path's edges only.
        int previous = 0;
        for (int node : result.best.order) {
          const double tau = (1.0 - options_.rho) * pheromone_(previous, node) +
                             options_.rho * options_.deposit / result.best.length;
          pheromone_(previous, node) = pheromone_(node, previous) = tau;
          previous = node;
        }
        break;
      }
      case AntColonyVariant::kMaxMin:
        pheromone_ *= 1.0 - options_.rho;
        Deposit(result.best.order, options_.deposit / result.best.length);
        ClampToMaxMin(result.best.length);
        break;
    }
    reweight_all();
    result.iterations = iteration + 1;
    if (options_.stagnation_iterations > 0 && since_improvement >= options_.stagnation_iterations)
      break;
  }
  result.budget_exhausted =
      result.iterations == iteration_budget &&
      !(options_.stagnation_iterations > 0 && since_improvement >= options_.stagnation_iterations);
  TwoOpt(distances, result.best);
  return result;
}

}  // namespace sceam
