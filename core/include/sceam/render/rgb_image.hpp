#pragma once

// 8-bit RGB pictures as the renderer produces them: row-major, row 0 = TOP of the image
// (as PNG stores it), three bytes per pixel.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sceam {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// Rendered images are at least 16 and at most 4096 pixels a side: the bound on what one
// request can make the renderer allocate (64 MB of colour and depth at the top).
inline constexpr int kMinRenderSide = 16;
inline constexpr int kMaxRenderSide = 4096;

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3 bytes

  RgbImage() = default;
  RgbImage(int width_px, int height_px, Rgb fill = {})
      : width(width_px),
        height(height_px),
        pixels(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3) {
    for (std::size_t i = 0; i < pixels.size(); i += 3) {
      pixels[i] = fill.r;
      pixels[i + 1] = fill.g;
      pixels[i + 2] = fill.b;
    }
  }

  bool Contains(int column, int row) const {
    return column >= 0 && row >= 0 && column < width && row < height;
  }
  std::size_t Offset(int column, int row) const {
    return (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(column)) *
           3;
  }
  Rgb At(int column, int row) const {
    const std::size_t i = Offset(column, row);
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
  void Set(int column, int row, Rgb colour) {
    const std::size_t i = Offset(column, row);
    pixels[i] = colour.r;
    pixels[i + 1] = colour.g;
    pixels[i + 2] = colour.b;
  }
};

}  // namespace sceam
