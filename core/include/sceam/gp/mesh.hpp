#pragma once

// A mesh is a regular grid of prediction points over a bounding box, spaced like
// numpy.linspace: column c sits at x = min.x + c * Width() / (width - 1), row r at
// y = min.y + r * Height() / (height - 1). Row 0 is the lowest y (the map frame's
// convention, not an image's). Arrays are indexed (row, col).

#include <Eigen/Core>

#include "sceam/geometry/polygon.hpp"

namespace sceam {

struct MeshGrid {
  BoundingBox box;
  int width = 0;
  int height = 0;

  double X(int col) const {
    return width > 1 ? box.min.x() + col * box.Width() / (width - 1) : box.min.x();
  }
  double Y(int row) const {
    return height > 1 ? box.min.y() + row * box.Height() / (height - 1) : box.min.y();
  }
  Point2 CellCenter(int col, int row) const { return {X(col), Y(row)}; }
  double CellWidth() const { return width > 1 ? box.Width() / (width - 1) : 0.0; }
  double CellHeight() const { return height > 1 ? box.Height() / (height - 1) : 0.0; }
};

using MeshValues = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MeshMask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A GP prediction on a MeshGrid: posterior mean and (when asked for) variance, and which
// cells lie inside the polygon the GP was trained on.
struct Mesh {
  MeshGrid grid;
  MeshValues mean;
  MeshValues variance;  // empty unless computed
  MeshMask inside;
};

}  // namespace sceam
