#include "sceam/grid/ray_casting.hpp"

#include <algorithm>

namespace sceam {

bool ClipSegment(double width, double height, double& x0, double& y0, double& x1, double& y1,
                 bool& end_clipped) {
  // Shrunk by a hair so that floor() of a clipped point is always a cell of the box.
  constexpr double kInset = 1e-9;
  const double dx = x1 - x0, dy = y1 - y0;
  double t_enter = 0.0, t_leave = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - kInset, width - kInset - x0, y0 - kInset, height - kInset - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_leave = std::min(t_leave, t);
    }
  }
  if (t_enter > t_leave) return false;
  end_clipped = t_leave < 1.0;
  const double start_x = x0, start_y = y0;
  x0 = start_x + t_enter * dx;
  y0 = start_y + t_enter * dy;
  x1 = start_x + t_leave * dx;
  y1 = start_y + t_leave * dy;
  return true;
}

}  // namespace sceam
