#pragma once

// Private to the GP: the vectorised inner loop of prediction.

#include <vector>

#include "sceam/gp/gp_options.hpp"

namespace sceam::detail {

// Training points in the layout the inner loop reads: coordinates in float (the kernel
// is evaluated in single precision, 8 lanes wide), weights in double.
struct WeightedPoints {
  std::vector<float> x;
  std::vector<float> y;
  std::vector<double> weight;
};

// sums[j] = Σ_i weight_i · k(|(cell_x[j], cell_y) − p_i|) for j < count, over one mesh
// row. Kernel values are single precision; sums accumulate in double so that the large
// alternating weights of a near-interpolating GP do not cancel away the result.
void KernelSumsAlongRow(const GpOptions& options, const WeightedPoints& points, const float* cell_x,
                        int count, float cell_y, double* sums);

// values[j] = k(|(cell_x[j], cell_y[j]) − p|) in double precision, signal variance
// included: the covariance matrix's columns and the variance's cross-covariances.
void KernelValues(const GpOptions& options, double point_x, double point_y, const double* cell_x,
                  const double* cell_y, int count, double* values);

}  // namespace sceam::detail
