#pragma once

namespace sceam {

enum class KernelType { kMatern52, kRbf };

enum class PriorMean {
  kZero,   // the method's GP
  kDepth,  // the exact distance to the boundary (what the method's text calls the GP's
           // mean function): the GP then models only the residual
};

struct GpOptions {
  KernelType kernel = KernelType::kMatern52;
  double length_scale_m = 2.0;
  double signal_variance = 1.0;
  double noise_variance = 1e-4;  // also the jitter that keeps the Cholesky factor stable
  PriorMean prior_mean = PriorMean::kZero;
};

}  // namespace sceam
