#pragma once

// 8-bit grey images as floor plans arrive: the map_server PGM and PNG files, decoded from
// bytes (core reads no files).

#include <cstdint>
#include <span>
#include <vector>

#include "sceam/common/result.hpp"

namespace sceam {

// Row-major pixels, row 0 = TOP of the image (as stored in PGM and PNG); 0 black, 255 white.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height values

  std::uint8_t At(int column, int row) const {
    return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(column)];
  }
};

// Each side is at most this many pixels, which bounds the memory a request can claim.
inline constexpr int kMaxGreyImageSide = 8192;

// Detects the format by its signature: binary (P5) or ASCII (P2) PGM with maxval up to 255
// (values are rescaled to 0..255; `#` comments in the header are allowed), or PNG of any
// colour type and bit depth (converted to 8-bit grey; alpha is ignored, as map_server's
// trinary mode does). Errors have field "image".
Result<GreyImage> DecodeGreyImage(std::span<const std::uint8_t> bytes);

}  // namespace sceam
