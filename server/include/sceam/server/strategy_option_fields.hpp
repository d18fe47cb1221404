#pragma once

// The JSON field list of core's decision-layer options (exploration/strategy_factory.hpp),
// walked by OptionsDecoder and OptionsEncoder. Defaults stay in core's structs. The bounds
// also cap the work one plan request can cause (samples, ant-colony budget). The goal
// region is not a config field: a session's region is its map.

#include "sceam/exploration/sceam_strategy.hpp"
#include "sceam/exploration/strategy_factory.hpp"
#include "sceam/server/option_visitors.hpp"
#include "sceam/server/viewpoint_option_fields.hpp"

namespace sceam::server {

inline constexpr EnumName<StrategyPreset> kStrategyPresets[] = {
    {"sceam", StrategyPreset::kSceam},
    {"isceam", StrategyPreset::kIsceam},
    {"nearest_frontier", StrategyPreset::kNearestFrontier},
    {"information_greedy", StrategyPreset::kInformationGreedy},
    {"hybrid25", StrategyPreset::kHybrid25},
    {"hybrid50", StrategyPreset::kHybrid50},
    {"hybrid75", StrategyPreset::kHybrid75}};
inline constexpr EnumName<FrontierGoalCell> kFrontierGoalCells[] = {
    {"closest", FrontierGoalCell::kClosest}, {"middle", FrontierGoalCell::kMiddle}};
inline constexpr EnumName<AntColonyVariant> kAntColonyVariants[] = {
    {"elitist", AntColonyVariant::kElitist},
    {"colony_system", AntColonyVariant::kColonySystem},
    {"max_min", AntColonyVariant::kMaxMin}};

inline constexpr int kMaxAntIterations = 100'000;

template <typename V>
void VisitFields(V& v, SceamMemoryOptions& o) {
  v.Number("search_radius_m", o.search_radius_m, {0.0, 1000.0});
  v.Number("radius_decay", o.radius_decay, {0.0, 1.0});
  v.Number("min_search_radius_m", o.min_search_radius_m, {0.0, 1000.0});
  v.Number("arrival_radius_m", o.arrival_radius_m, {0.0, 1000.0});
}

template <typename V>
void VisitFields(V& v, InformativeMeshOptions& o) {
  v.Number("p_low", o.p_low, {0.0, 1.0});
  v.Number("p_high", o.p_high, {0.0, 1.0});
  v.Integer("max_samples", o.max_samples, {1, kMaxGpSamples});
  v.Seed("seed", o.seed);
  v.Object("gp", o.gp);
}

template <typename V>
void VisitFields(V& v, IsceamOptions& o) {
  v.Object("informative", o.informative);
  v.Number("informative_weight", o.informative_weight, {0.0, 1000.0});
  v.Number("zeta", o.zeta, {0.0, 1.0});
  v.Number("peak_min_distance_m", o.peak_min_distance_m, {0.0, 100.0});
  v.Number("fallback_radius_m", o.fallback_radius_m, {0.0, 100.0});
}

template <typename V>
void VisitFields(V& v, CellThresholds& o) {
  v.Number("occupied", o.occupied, {0.0, 1.0});
}

template <typename V>
void VisitFields(V& v, FrontierDetectionOptions& o) {
  v.Number("min_frontier_size_m", o.min_frontier_size_m, {0.0, 100.0});
  v.Object("thresholds", o.thresholds);
  v.Number("free_below", o.free_below, {0.0, 1.0});
  v.Number("start_search_radius_m", o.start_search_radius_m, {0.0, 100.0});
}

// The presets set potential_scale and gain_scale; the values here serve none of them but
// stay readable so that a config round-trips.
template <typename V>
void VisitFields(V& v, FrontierStrategyOptions& o) {
  v.Object("detection", o.detection);
  v.Number("potential_scale", o.potential_scale, {0.0, 1e6});
  v.Number("gain_scale", o.gain_scale, {0.0, 1e6});
  v.Choice("goal_cell", o.goal_cell, kFrontierGoalCells);
  v.Number("reopened_radius_m", o.reopened_radius_m, {0.0, 100.0});
}

template <typename V>
void VisitFields(V& v, CompletionOptions& o) {
  v.Boolean("frontiers", o.frontiers);
  v.Object("frontier", o.frontier);
  v.Number("left_behind_radius_m", o.left_behind_radius_m, {0.0, 100.0});
}

template <typename V>
void VisitFields(V& v, PathPlanningOptions& o) {
  v.Number("resolution_m", o.resolution_m, {0.01, 10.0});
  v.Number("robot_radius_m", o.robot_radius_m, {0.0, 10.0});
  v.Object("thresholds", o.thresholds);
  v.Boolean("unknown_is_traversable", o.unknown_is_traversable);
  v.Number("goal_snap_radius_m", o.goal_snap_radius_m, {0.0, 100.0});
  v.Number("squeeze_radius_m", o.squeeze_radius_m, {0.0, 10.0});
}

template <typename V>
void VisitFields(V& v, AntColonyOptions& o) {
  v.Choice("variant", o.variant, kAntColonyVariants);
  v.Integer("colony_size", o.colony_size, {1, 1000});
  v.Integer("iterations", o.iterations, {1, kMaxAntIterations});
  v.Number("alpha", o.alpha, {0.0, 100.0});
  v.Number("beta", o.beta, {0.0, 100.0});
  v.Number("rho", o.rho, {0.0, 1.0});
  v.Number("deposit", o.deposit, {0.0, 1e6});
  v.Number("elitist_weight", o.elitist_weight, {0.0, 1e6});
  v.Number("exploitation", o.exploitation, {0.0, 1.0});
  v.Number("local_evaporation", o.local_evaporation, {0.0, 1.0});
  v.Number("max_min_best_chance", o.max_min_best_chance, {0.0, 1.0});
  v.Boolean("two_opt_each_iteration", o.two_opt_each_iteration);
  v.Integer("stagnation_iterations", o.stagnation_iterations, {0, kMaxAntIterations});
  v.Seed("seed", o.seed);
}

template <typename V>
void VisitFields(V& v, GoalOrderOptions& o) {
  v.Integer("exact_max_goals", o.exact_max_goals, {0, 16});
  v.Object("ant_colony", o.ant_colony);
}

template <typename V>
void VisitFields(V& v, GoalPlanningOptions& o) {
  v.Object("paths", o.paths);
  v.Object("order", o.order);
  v.Number("blacklist_radius_m", o.blacklist_radius_m, {0.0, 100.0});
  v.Number("id_match_radius_m", o.id_match_radius_m, {0.0, 100.0});
}

}  // namespace sceam::server
