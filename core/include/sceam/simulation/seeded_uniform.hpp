#pragma once

// Uniform draws that are the same on every machine: the standard distributions' algorithms
// are left to the library (as is std::shuffle's), so the simulator builds its own on
// mt19937_64, whose output is fully specified.

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace sceam {

class SeededUniform {
 public:
  explicit SeededUniform(std::uint64_t seed) : engine_(seed) {}

  // In [0, 1), from the top 53 bits.
  double Next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Between(double low, double high) { return low + (high - low) * Next(); }
  // In [low, high], both included.
  int Integer(int low, int high) {
    return low + static_cast<int>(Next() * static_cast<double>(high - low + 1));
  }
  // Fisher–Yates.
  template <typename T>
  void Shuffle(std::vector<T>& values) {
    for (std::size_t i = values.size(); i > 1; --i) {
      const auto j = static_cast<std::size_t>(Next() * static_cast<double>(i));
      std::swap(values[i - 1], values[j]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sceam
