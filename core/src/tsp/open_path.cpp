#include "sceam/tsp/open_path.hpp"

namespace sceam {

double OpenPathLength(const Eigen::MatrixXd& distances, std::span<const int> order) {
  double length = 0.0;
  int previous = 0;
  for (int node : order) {
    length += distances(previous, node);
    previous = node;
  }
  return length;
}

bool IsOpenPathOrder(std::span<const int> order, int node_count) {
  if (static_cast<int>(order.size()) != node_count - 1) return false;
  std::vector<bool> seen(static_cast<std::size_t>(node_count), false);
  for (int node : order) {
    if (node < 1 || node >= node_count || seen[node]) return false;
    seen[node] = true;
  }
  return true;
}

}  // namespace sceam
