#pragma once

#include "sceam/render/rgb_image.hpp"

namespace sceam {

// Matplotlib's viridis (van der Walt & Smith, 2015: perceptually uniform, readable in
// greyscale and by colour-blind viewers), interpolated linearly between nine of its stops.
// `t` is clamped to [0, 1]; 0 is dark violet, 1 yellow.
Rgb Viridis(double t);

// `colour` with each channel multiplied by `factor` (>= 0), saturating at 255.
Rgb Shade(Rgb colour, double factor);

}  // namespace sceam
