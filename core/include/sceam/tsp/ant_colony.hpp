#pragma once

#include <random>
#include <vector>

#include "sceam/tsp/ant_colony_options.hpp"
#include "sceam/tsp/open_path.hpp"

namespace sceam {

struct AntColonyResult {
  OpenPath best;
  int iterations = 0;             // iterations run
  bool budget_exhausted = false;  // false: stopped on stagnation (or nothing to order)
};

// Ant colony optimisation of an open path from node 0 (Dorigo & Stützle, "Ant Colony
// Optimization", 2004, ch. 3): every ant starts at the robot and picks the next goal j
// with probability ∝ tau_ij^alpha (1 / d_ij)^beta (ACS: the best such edge with
// probability q0); pheromone evaporates by rho and is laid on the paths the variant
// rewards. Anytime: it runs at most `iteration_budget` iterations and keeps the best path
// seen. Deterministic for a seed on every machine (mt19937_64, doubles made by hand).
class AntColony {
 public:
  explicit AntColony(const AntColonyOptions& options) : options_(options) {}

  AntColonyResult Solve(const Eigen::MatrixXd& distances, int iteration_budget);
  AntColonyResult Solve(const Eigen::MatrixXd& distances) {
    return Solve(distances, options_.iterations);
  }

 private:
  double Uniform() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }
  void Reweight(int i, int j);
  std::vector<int> BuildPath();
  void Deposit(const std::vector<int>& order, double amount);
  void Evaporate(double keep);
  void ClampToMaxMin(double best_length);

  AntColonyOptions options_;
  std::mt19937_64 random_;
  const Eigen::MatrixXd* distances_ = nullptr;
  int nodes_ = 0;
  Eigen::MatrixXd heuristic_;  // (1 / d)^beta
  Eigen::MatrixXd pheromone_;
  Eigen::MatrixXd weight_;  // pheromone^alpha * heuristic
  double initial_pheromone_ = 1.0;
  std::vector<double> wheel_;
  std::vector<int> candidates_;
};

}  // namespace sceam
