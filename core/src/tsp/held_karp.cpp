#include "sceam/tsp/held_karp.hpp"

#include <cassert>
#include <cstdint>

namespace sceam {

OpenPath HeldKarpOpenPath(const Eigen::MatrixXd& distances) {
  const int goals = static_cast<int>(distances.rows()) - 1;
  assert(goals <= kHeldKarpMaxGoals && distances.rows() == distances.cols());
  OpenPath path;
  if (goals <= 0) {
    path.length = 0.0;
    return path;
  }
  const std::size_t sets = std::size_t{1} << goals;
  const double infinity = std::numeric_limits<double>::infinity();
  // Goal j is node j + 1; best[S * goals + j] is a path ending at goal j.
  std::vector<double> best(sets * goals, infinity);
  std::vector<std::int8_t> previous(sets * goals, -1);
  for (int j = 0; j < goals; ++j) best[(std::size_t{1} << j) * goals + j] = distances(0, j + 1);
  for (std::size_t set = 1; set < sets; ++set) {
    for (int j = 0; j < goals; ++j) {
      const double here = best[set * goals + j];
      if (!(set >> j & 1) || here == infinity) continue;
      for (int k = 0; k < goals; ++k) {
        if (set >> k & 1) continue;
        const std::size_t next = (set | std::size_t{1} << k) * goals + k;
        const double length = here + distances(j + 1, k + 1);
        if (length < best[next]) {
          best[next] = length;
          previous[next] = static_cast<std::int8_t>(j);
        }
      }
    }
  }
  std::size_t set = sets - 1;
  int last = 0;
  for (int j = 1; j < goals; ++j) {
    if (best[set * goals + j] < best[set * goals + last]) last = j;
  }
  path.length = best[set * goals + last];
  path.order.resize(static_cast<std::size_t>(goals));
  for (int position = goals - 1; position >= 0; --position) {
    path.order[static_cast<std::size_t>(position)] = last + 1;
    const int before = previous[set * goals + last];
    set &= ~(std::size_t{1} << last);
    last = before;
  }
  return path;
}

}  // namespace sceam
