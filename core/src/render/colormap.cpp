#include "sceam/render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sceam {
namespace {

// Viridis at t = 0, 1/8, ..., 1 (matplotlib's _viridis_data, rounded to bytes).
constexpr std::array<Rgb, 9> kViridisStops{{{68, 1, 84},
                                            {72, 40, 120},
                                            {62, 73, 137},
                                            {49, 104, 142},
                                            {38, 130, 142},
                                            {31, 158, 137},
                                            {53, 183, 121},
                                            {110, 206, 88},
                                            {253, 231, 37}}};

std::uint8_t Mix(std::uint8_t a, std::uint8_t b, double f) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
}

}  // namespace

Rgb Viridis(double t) {
  if (!(t > 0.0)) t = 0.0;  // NaN too
  t = std::min(t, 1.0);
  const double scaled = t * (kViridisStops.size() - 1);
  const std::size_t low =
      std::min<std::size_t>(static_cast<std::size_t>(scaled), kViridisStops.size() - 2);
  const double f = scaled - static_cast<double>(low);
  const Rgb& a = kViridisStops[low];
  const Rgb& b = kViridisStops[low + 1];
  return {Mix(a.r, b.r, f), Mix(a.g, b.g, f), Mix(a.b, b.b, f)};
}

Rgb Shade(Rgb colour, double factor) {
  auto channel = [factor](std::uint8_t value) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(value * factor), 0L, 255L));
  };
  return {channel(colour.r), channel(colour.g), channel(colour.b)};
}

}  // namespace sceam
