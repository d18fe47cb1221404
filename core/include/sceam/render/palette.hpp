#pragma once

#include <cstdint>

#include "sceam/render/rgb_image.hpp"

namespace sceam {

// The colours of the rendered views, in one place so that tests and the web page's
// legend agree with the pictures. The background is not a grey, so that it cannot be
// mistaken for a map cell.
struct Palette {
  static constexpr Rgb kBackground{247, 248, 252};
  static constexpr Rgb kOutline{31, 94, 204};
  static constexpr Rgb kTrajectory{242, 140, 12};
  static constexpr Rgb kTrajectoryNode{250, 205, 150};
  static constexpr Rgb kViewpoint{214, 25, 60};
  static constexpr Rgb kMarkerBorder{255, 255, 255};
  static constexpr Rgb kGoal{20, 150, 70};
  static constexpr Rgb kRobot{110, 40, 170};
  static constexpr Rgb kInk{20, 20, 20};
  static constexpr std::uint8_t kUnknownGrey = 205;  // map_server's unknown
};

}  // namespace sceam
