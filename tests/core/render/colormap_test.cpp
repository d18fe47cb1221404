#include "sceam/render/colormap.hpp"

#include <gtest/gtest.h>

#include "png_test_util.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam {
namespace {

TEST(ColormapTest, ViridisEndsAndMiddle) {
  EXPECT_EQ(Viridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(Viridis(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(Viridis(0.5), (Rgb{38, 130, 142}));
  EXPECT_EQ(Viridis(-3.0), Viridis(0.0));
  EXPECT_EQ(Viridis(7.0), Viridis(1.0));
  EXPECT_EQ(Viridis(std::nan("")), Viridis(0.0));
}

TEST(ColormapTest, ViridisGetsLighterAlongTheMap) {
  for (double t = 0.0; t < 1.0; t += 0.05) {
    const Rgb a = Viridis(t), b = Viridis(t + 0.05);
    EXPECT_LE(a.g, b.g) << t;  // viridis' luminance, and green, rise monotonically
  }
}

TEST(PngEncoderTest, RgbRoundTrip) {
  RgbImage image(7, 3, {1, 2, 3});
  image.Set(6, 0, {250, 0, 10});
  image.Set(0, 2, {0, 200, 99});
  const RgbImage decoded = testing::DecodePngRgb(EncodePng(image, 1));
  ASSERT_EQ(decoded.width, 7);
  ASSERT_EQ(decoded.height, 3);
  EXPECT_EQ(decoded.pixels, image.pixels);
}

TEST(PngEncoderTest, GreyIsGreyInRgb) {
  GreyImage grey{2, 2, {0, 64, 128, 255}};
  const RgbImage decoded = testing::DecodePngRgb(EncodePng(grey));
  ASSERT_EQ(decoded.width, 2);
  EXPECT_EQ(decoded.At(1, 0), (Rgb{64, 64, 64}));
  EXPECT_EQ(decoded.At(0, 1), (Rgb{128, 128, 128}));
}

}  // namespace
}  // namespace sceam
