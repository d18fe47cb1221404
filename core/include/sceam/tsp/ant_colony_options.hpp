#pragma once

#include <cstdint>

namespace sceam {

enum class AntColonyVariant {
  kElitist,       // Ant System with elitist ants (Dorigo, Maniezzo & Colorni 1996)
  kColonySystem,  // Ant Colony System (Dorigo & Gambardella 1997)
  kMaxMin,        // MAX–MIN Ant System (Stützle & Hoos 2000)
};

// Defaults are the method's colony (20 ants, 100 steps, alpha 1, beta 3, rho 0.1, Q 1);
// the variant is ours: MAX–MIN with 2-opt is the strongest of the three on small
// instances, and the method's own rule (plain Ant System) is kElitist with weight 0.
struct AntColonyOptions {
  AntColonyVariant variant = AntColonyVariant::kMaxMin;
  int colony_size = 20;
  int iterations = 100;               // the budget when the caller gives none
  double alpha = 1.0;                 // weight of the pheromone
  double beta = 3.0;                  // weight of the heuristic 1 / distance
  double rho = 0.1;                   // evaporation per iteration
  double deposit = 1.0;               // Q: an ant lays Q / length on its path
  double elitist_weight = 5.0;        // kElitist: the best path's extra deposits
  double exploitation = 0.9;          // kColonySystem: q0, the chance of taking the best edge
  double local_evaporation = 0.1;     // kColonySystem: xi
  double max_min_best_chance = 0.05;  // kMaxMin: p_best, which sets tau_min from tau_max
  // 2-opt on each iteration's best ant before it deposits (ant colony with local search);
  // the final best is always 2-opted.
  bool two_opt_each_iteration = true;
  // Stop after this many iterations without improvement (0: run the whole budget).
  int stagnation_iterations = 50;
  std::uint64_t seed = 0;
};

}  // namespace sceam
