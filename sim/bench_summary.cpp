#include "bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace sceam::sim {
namespace {

std::optional<double> Percent(const std::optional<double>& fraction) {
  return fraction ? std::optional<double>(100.0 * *fraction) : std::nullopt;
}

std::string Format(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

template <typename Keep>
std::vector<const ExperimentResult*> RunsWhere(const std::vector<ExperimentResult>& results,
                                               Keep&& keep) {
  std::vector<const ExperimentResult*> runs;
  for (const ExperimentResult& result : results) {
    if (keep(result)) runs.push_back(&result);
  }
  return runs;
}

std::vector<const ExperimentResult*> RunsOf(const std::vector<ExperimentResult>& results,
                                            StrategyPreset strategy) {
  return RunsWhere(results, [&](const ExperimentResult& r) { return r.strategy == strategy; });
}

double DecisionMeanMs(const ExperimentResult& result) {
  const std::vector<double>& each = result.timings.decision_s;
  return each.empty() ? 0.0 : 1e3 * std::accumulate(each.begin(), each.end(), 0.0) / each.size();
}

}  // namespace

std::vector<MetricColumn> BenchColumns() {
  using R = const ExperimentResult&;
  return {
      {"area_explored_percent", "area %", 1, [](R r) { return Percent(r.metrics.area_explored); }},
      {"explorable_percent", "explorable %", 1,
       [](R r) { return Percent(r.metrics.explorable_fraction); }},
      {"area_of_explorable_percent", "area of explorable %", 1,
       [](R r) { return Percent(r.metrics.area_explored_of_explorable); }},
      {"false_free_percent", "false free %", 2, [](R r) { return r.metrics.false_free_percent; }},
      {"completed_percent", "done %", 0, [](R r) { return r.metrics.completed ? 100.0 : 0.0; }},
      {"rooms_visited_percent", "rooms %", 1,
       [](R r) { return Percent(r.metrics.rooms_visited_fraction); }},
      {"path_length_m", "path m", 1, [](R r) { return r.metrics.path_length_m; }},
      {"oracle_ratio", "oracle ratio", 2, [](R r) { return r.metrics.oracle_ratio; }},
      {"viewpoint_error_mean_m", "vp error m", 2,
       [](R r) { return r.metrics.viewpoint_error_mean_m; }},
      {"viewpoint_goal_error_mean_m", "vp goals' error m", 2,
       [](R r) { return r.metrics.viewpoint_goal_error_mean_m; }},
      {"path_repetition_percent", "repeat %", 1,
       [](R r) { return std::optional<double>(100.0 * r.metrics.path_repetition); }},
      {"sim_time_s", "sim s", 0, [](R r) { return r.metrics.sim_time_s; }},
      {"decisions", "decisions", 1, [](R r) { return double(r.metrics.decisions); }},
      {"goals_reached", "reached", 1, [](R r) { return double(r.metrics.goals_reached); }},
      {"goals_failed", "failed", 1, [](R r) { return double(r.metrics.goals_failed); }},
      {"trajectory_rms_error_m", "pose rms m", 3,
       [](R r) { return r.metrics.trajectory_rms_error_m; }},
      {"decision_mean_ms", "decision ms (wall)", 1,
       [](R r) { return std::optional<double>(DecisionMeanMs(r)); }},
      {"wall_s", "run s (wall)", 2, [](R r) { return std::optional<double>(r.wall_s); }},
  };
}

MetricStatistics Summarise(const std::vector<const ExperimentResult*>& runs,
                           const MetricColumn& column) {
  std::vector<double> values;
  for (const ExperimentResult* run : runs) {
    if (const std::optional<double> value = column.value(*run)) values.push_back(*value);
  }
  MetricStatistics statistics;
  statistics.count = static_cast<int>(values.size());
  if (values.empty()) return statistics;
  statistics.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  if (values.size() > 1) {
    double squares = 0.0;
    for (double value : values) squares += (value - statistics.mean) * (value - statistics.mean);
    statistics.spread = std::sqrt(squares / (values.size() - 1));
  }
  return statistics;
}

std::string BenchMarkdown(const std::vector<ExperimentResult>& results,
                          const std::vector<StrategyPreset>& strategies) {
  std::ostringstream table;
  const std::vector<MetricColumn> columns = BenchColumns();
  table << "| strategy | runs |";
  for (const MetricColumn& column : columns) table << " " << column.header << " |";
  table << "\n|---|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) table << "---|";
  table << "\n";
  for (StrategyPreset strategy : strategies) {
    const std::vector<const ExperimentResult*> runs = RunsOf(results, strategy);
    table << "| " << ToString(strategy) << " | " << runs.size() << " |";
    for (const MetricColumn& column : columns) {
      const MetricStatistics statistics = Summarise(runs, column);
      if (statistics.count == 0) {
        table << " – |";
      } else {
        table << " " << Format(statistics.mean, column.decimals) << " ± "
              << Format(statistics.spread, column.decimals) << " |";
      }
    }
    table << "\n";
  }
  return table.str();
}

std::string BenchSummaryCsv(const std::vector<ExperimentResult>& results,
                            const std::vector<StrategyPreset>& strategies) {
  std::ostringstream csv;
  csv << "strategy,metric,mean,spread,count\n";
  const std::vector<MetricColumn> columns = BenchColumns();
  for (StrategyPreset strategy : strategies) {
    const std::vector<const ExperimentResult*> runs = RunsOf(results, strategy);
    for (const MetricColumn& column : columns) {
      const MetricStatistics statistics = Summarise(runs, column);
      csv << ToString(strategy) << "," << column.key << "," << Format(statistics.mean, 6) << ","
          << Format(statistics.spread, 6) << "," << statistics.count << "\n";
    }
  }
  return csv.str();
}

std::string BenchByPlanMarkdown(const std::vector<ExperimentResult>& results,
                                const std::vector<StrategyPreset>& strategies) {
  std::vector<std::string> plans;
  for (const ExperimentResult& result : results) {
    if (std::find(plans.begin(), plans.end(), result.plan) == plans.end()) {
      plans.push_back(result.plan);
    }
  }
  const MetricColumn shown[] = {
      {"", "area %", 1, [](const ExperimentResult& r) { return Percent(r.metrics.area_explored); }},
      {"", "of explorable %", 1,
       [](const ExperimentResult& r) { return Percent(r.metrics.area_explored_of_explorable); }},
      {"", "rooms %", 0,
       [](const ExperimentResult& r) { return Percent(r.metrics.rooms_visited_fraction); }},
      {"", "path m", 1,
       [](const ExperimentResult& r) { return std::optional<double>(r.metrics.path_length_m); }},
  };
  std::ostringstream table;
  table << "| plan | explorable % |";
  for (StrategyPreset strategy : strategies) {
    table << " " << ToString(strategy) << ": area % / of explorable % / rooms % / path m |";
  }
  table << "\n|---|---|";
  for (std::size_t i = 0; i < strategies.size(); ++i) table << "---|";
  table << "\n";
  const MetricColumn explorable{
      "", "", 1, [](const ExperimentResult& r) { return Percent(r.metrics.explorable_fraction); }};
  for (const std::string& plan : plans) {
    const std::vector<const ExperimentResult*> of_plan =
        RunsWhere(results, [&](const ExperimentResult& r) { return r.plan == plan; });
    table << "| " << plan << " | " << Format(Summarise(of_plan, explorable).mean, 1) << " |";
    for (StrategyPreset strategy : strategies) {
      const std::vector<const ExperimentResult*> runs = RunsWhere(
          results,
          [&](const ExperimentResult& r) { return r.plan == plan && r.strategy == strategy; });
      std::string cell;
      for (const MetricColumn& column : shown) {
        const MetricStatistics statistics = Summarise(runs, column);
        if (!cell.empty()) cell += " / ";
        cell += statistics.count == 0 ? "–" : Format(statistics.mean, column.decimals);
      }
      table << " " << cell << " |";
    }
    table << "\n";
  }
  return table.str();
}

std::string BenchRunsCsv(const std::vector<ExperimentResult>& results) {
  std::ostringstream csv;
  const std::vector<MetricColumn> columns = BenchColumns();
  csv << "plan,strategy,seed,stop_reason";
  for (const MetricColumn& column : columns) csv << "," << column.key;
  csv << "\n";
  for (const ExperimentResult& result : results) {
    csv << result.plan << "," << ToString(result.strategy) << "," << result.seed << ","
        << result.metrics.stop_reason;
    for (const MetricColumn& column : columns) {
      const std::optional<double> value = column.value(result);
      csv << "," << (value ? Format(*value, 6) : "");
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace sceam::sim
