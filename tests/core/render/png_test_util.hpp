#pragma once

// Decodes the renderer's PNG bytes back into pixels with libpng's own reader, so that the
// tests check the picture a client would see, not the renderer's buffer.

#include <png.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "sceam/render/rgb_image.hpp"

namespace sceam::testing {

inline RgbImage DecodePngRgb(const std::string& bytes) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    ADD_FAILURE() << "not a PNG: " << image.message;
    return {};
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage decoded(static_cast<int>(image.width), static_cast<int>(image.height));
  if (!png_image_finish_read(&image, nullptr, decoded.pixels.data(), 0, nullptr)) {
    ADD_FAILURE() << "PNG did not decode: " << image.message;
  }
  png_image_free(&image);
  return decoded;
}

inline int ChannelDistance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

inline ::testing::AssertionResult ColourNear(Rgb actual, Rgb expected, int tolerance) {
  if (ChannelDistance(actual, expected) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pixel (" << int(actual.r) << "," << int(actual.g) << "," << int(actual.b)
         << ") is not within " << tolerance << " of (" << int(expected.r) << "," << int(expected.g)
         << "," << int(expected.b) << ")";
}

// The largest per-pixel channel difference of two equally sized images.
inline int MaxDifference(const RgbImage& a, const RgbImage& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  }
  return worst;
}

}  // namespace sceam::testing
