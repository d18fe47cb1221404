#pragma once

// Standard normal samples that are the same on every machine: std::normal_distribution's
// algorithm is left to the library, so it is not used. mt19937_64 (fully specified) feeds
// the Box-Muller transform.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace sceam {

class SeededGaussian {
 public:
  explicit SeededGaussian(std::uint64_t seed) : engine_(seed) {}

  double Sample() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // Uniforms in (0, 1]: 53 random bits, never zero, so the logarithm is finite.
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return radius * std::cos(2.0 * std::numbers::pi * u2);
  }

  double Sample(double sigma) { return sigma * Sample(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sceam
