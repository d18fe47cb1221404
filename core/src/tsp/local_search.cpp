#include "sceam/tsp/local_search.hpp"

#include <algorithm>

namespace sceam {

OpenPath NearestNeighbourOpenPath(const Eigen::MatrixXd& distances) {
  const int nodes = static_cast<int>(distances.rows());
  OpenPath path;
  std::vector<bool> visited(static_cast<std::size_t>(std::max(nodes, 1)), false);
  int current = 0;
  visited[0] = true;
  for (int step = 1; step < nodes; ++step) {
    int next = -1;
    for (int candidate = 1; candidate < nodes; ++candidate) {
      if (visited[candidate]) continue;
      if (next < 0 || distances(current, candidate) < distances(current, next)) next = candidate;
    }
    visited[next] = true;
    path.order.push_back(next);
    current = next;
  }
  path.length = OpenPathLength(distances, path.order);
  return path;
}

bool TwoOpt(const Eigen::MatrixXd& distances, OpenPath& path) {
  // Work on the full node sequence with the start in front: nodes[0] = 0.
  std::vector<int> nodes{0};
  nodes.insert(nodes.end(), path.order.begin(), path.order.end());
  const int last = static_cast<int>(nodes.size()) - 1;
  constexpr double kMinGain = 1e-9;  // metres; stops cycling on rounding noise
  bool changed = false;
  for (bool improved = true; improved;) {
    improved = false;
    for (int i = 0; i + 1 < last; ++i) {
      const int a = nodes[i], b = nodes[i + 1];
      for (int k = i + 2; k <= last; ++k) {
        const int c = nodes[k];
        // Replace (a, b) and (c, d) by (a, c) and (b, d); at the end there is no d.
        double delta = distances(a, c) - distances(a, b);
        if (k < last) delta += distances(b, nodes[k + 1]) - distances(c, nodes[k + 1]);
        if (delta < -kMinGain) {
          std::reverse(nodes.begin() + i + 1, nodes.begin() + k + 1);
          improved = changed = true;
          break;
        }
      }
    }
  }
  if (changed) {
    path.order.assign(nodes.begin() + 1, nodes.end());
    path.length = OpenPathLength(distances, path.order);
  }
  return changed;
}

}  // namespace sceam
