#pragma once

// PNG bytes of an image (core writes no files; the caller stores or sends them).

#include <string>

#include "sceam/io/grey_image.hpp"
#include "sceam/render/rgb_image.hpp"

namespace sceam {

// zlib's levels: 1 is several times faster than 6 on rendered pictures and only slightly
// larger, because flat colours dominate them.
inline constexpr int kDefaultPngCompression = 6;

std::string EncodePng(const GreyImage& image, int compression_level = kDefaultPngCompression);
std::string EncodePng(const RgbImage& image, int compression_level = kDefaultPngCompression);

}  // namespace sceam
