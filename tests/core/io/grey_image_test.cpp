#include "sceam/io/grey_image.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <string>
#include <vector>

namespace sceam {
namespace {

std::vector<std::uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

// Encodes `samples` (one row after the other, `format`'s channels per pixel) as a PNG.
std::vector<std::uint8_t> EncodePng(int width, int height, png_uint_32 format,
                                    const std::vector<std::uint8_t>& samples,
                                    const std::vector<std::uint8_t>& colormap = {}) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  image.colormap_entries = static_cast<png_uint_32>(colormap.size() / 3);
  png_alloc_size_t size = 0;
  const void* map = colormap.empty() ? nullptr : colormap.data();
  EXPECT_TRUE(png_image_write_to_memory(&image, nullptr, &size, 0, samples.data(), 0, map));
  std::vector<std::uint8_t> png(size);
  EXPECT_TRUE(png_image_write_to_memory(&image, png.data(), &size, 0, samples.data(), 0, map))
      << image.message;
  png.resize(size);
  return png;
}

// The IHDR colour type: 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA.
int ColourType(const std::vector<std::uint8_t>& png) { return png.at(25); }

void ExpectImageError(const Result<GreyImage>& result, const std::string& words) {
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().field, "image");
  EXPECT_NE(result.error().message.find(words), std::string::npos) << result.error().message;
}

class GreyImageTest : public ::testing::Test {};

TEST_F(GreyImageTest, DecodesBinaryPgmWithCommentTopRowFirst) {
  std::vector<std::uint8_t> pgm = Bytes("P5\n# CREATOR: map_saver.cpp 0.050 m/pix\n3 2\n255\n");
  pgm.insert(pgm.end(), {0, 128, 255, 205, 254, '\n'});  // '\n' = 10 is a pixel value here
  const Result<GreyImage> image = DecodeGreyImage(pgm);
  ASSERT_TRUE(image.ok()) << image.error().ToString();
  EXPECT_EQ(image->width, 3);
  EXPECT_EQ(image->height, 2);
  EXPECT_EQ(image->pixels, (std::vector<std::uint8_t>{0, 128, 255, 205, 254, 10}));
  EXPECT_EQ(image->At(2, 0), 255);
  EXPECT_EQ(image->At(0, 1), 205);
}

TEST_F(GreyImageTest, DecodesAsciiPgmAndRescalesMaxval) {
  const Result<GreyImage> image =
      DecodeGreyImage(Bytes("P2\n# comment\n3 2 # trailing\n15\n0 15 7\n 1\t14\n3\n"));
  ASSERT_TRUE(image.ok()) << image.error().ToString();
  EXPECT_EQ(image->pixels, (std::vector<std::uint8_t>{0, 255, 119, 17, 238, 51}));
}

TEST_F(GreyImageTest, RejectsBrokenPgm) {
  ExpectImageError(DecodeGreyImage(Bytes("P5\n3 2\n255\n\x01\x02\x03\x04\x05")),
                   "truncated: expected 6 pixel bytes, got 5");
  ExpectImageError(DecodeGreyImage(Bytes("P5\n3 ")), "header is truncated");
  ExpectImageError(DecodeGreyImage(Bytes("P2\n2 2\n255\n1 2 3")), "expected 4 values, got 3");
  ExpectImageError(DecodeGreyImage(Bytes("P2\n2 1\n100\n1 101")), "exceeds maxval 100");
  ExpectImageError(DecodeGreyImage(Bytes("P5\n1 1\n65535\n\x01\x02")), "maxval 65535");
  ExpectImageError(DecodeGreyImage(Bytes("P5\n0 3\n255\n")), "zero width or height");
}

TEST_F(GreyImageTest, RejectsImagesLargerThanTheLimit) {
  ExpectImageError(DecodeGreyImage(Bytes("P5\n8193 1\n255\n")),
                   "8193 x 1 pixels, larger than the limit of 8192 x 8192");
  ExpectImageError(DecodeGreyImage(Bytes("P5\n1 99999999999999999999\n255\n")), "larger");
  const std::vector<std::uint8_t> wide =
      EncodePng(1, 8193, PNG_FORMAT_GRAY, std::vector<std::uint8_t>(8193, 254));
  ExpectImageError(DecodeGreyImage(wide), "1 x 8193 pixels");
}

TEST_F(GreyImageTest, RejectsUnknownFormatsAndEmptyData) {
  ExpectImageError(DecodeGreyImage(Bytes("GIF89a....")), "unknown image format");
  ExpectImageError(DecodeGreyImage(Bytes("P6\n1 1\n255\nabc")), "unknown image format");
  ExpectImageError(DecodeGreyImage({}), "no image data");
}

TEST_F(GreyImageTest, DecodesGreyAndGreyAlphaPng) {
  const std::vector<std::uint8_t> grey = EncodePng(2, 2, PNG_FORMAT_GRAY, {0, 205, 254, 255});
  ASSERT_EQ(ColourType(grey), 0);
  const Result<GreyImage> image = DecodeGreyImage(grey);
  ASSERT_TRUE(image.ok()) << image.error().ToString();
  EXPECT_EQ(image->pixels, (std::vector<std::uint8_t>{0, 205, 254, 255}));

  // Alpha is ignored, not composited: a transparent free pixel stays free.
  const std::vector<std::uint8_t> grey_alpha =
      EncodePng(3, 1, PNG_FORMAT_GA, {254, 255, 205, 0, 0, 128});
  ASSERT_EQ(ColourType(grey_alpha), 4);
  const Result<GreyImage> alpha_image = DecodeGreyImage(grey_alpha);
  ASSERT_TRUE(alpha_image.ok()) << alpha_image.error().ToString();
  EXPECT_EQ(alpha_image->pixels, (std::vector<std::uint8_t>{254, 205, 0}));
}

// Every grey level survives the colour-to-grey conversion exactly, which the thresholds
// (205 unknown, 206 free by default) depend on.
TEST_F(GreyImageTest, DecodesRgbAndRgbaPngToTheSameGrey) {
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint8_t> rgba;
  std::vector<std::uint8_t> expected;
  for (int value = 0; value < 256; ++value) {
    const auto v = static_cast<std::uint8_t>(value);
    rgb.insert(rgb.end(), {v, v, v});
    rgba.insert(rgba.end(), {v, v, v, static_cast<std::uint8_t>(255 - value)});
    expected.push_back(v);
  }
  for (const auto& [format, samples, colour_type] :
       {std::tuple{PNG_FORMAT_RGB, rgb, 2}, std::tuple{PNG_FORMAT_RGBA, rgba, 6}}) {
    const std::vector<std::uint8_t> png = EncodePng(16, 16, format, samples);
    ASSERT_EQ(ColourType(png), colour_type);
    const Result<GreyImage> image = DecodeGreyImage(png);
    ASSERT_TRUE(image.ok()) << image.error().ToString();
    EXPECT_EQ(image->width, 16);
    EXPECT_EQ(image->pixels, expected) << "colour type " << colour_type;
  }
}

TEST_F(GreyImageTest, DecodesPalettePng) {
  // lab_e.png style: a two-entry palette, index 0 black, index 1 white.
  const std::vector<std::uint8_t> colormap = {0, 0, 0, 255, 255, 255, 205, 205, 205};
  const std::vector<std::uint8_t> png =
      EncodePng(4, 1, PNG_FORMAT_RGB_COLORMAP, {1, 0, 2, 1}, colormap);
  ASSERT_EQ(ColourType(png), 3);
  const Result<GreyImage> image = DecodeGreyImage(png);
  ASSERT_TRUE(image.ok()) << image.error().ToString();
  EXPECT_EQ(image->pixels, (std::vector<std::uint8_t>{255, 0, 205, 255}));
}

TEST_F(GreyImageTest, RejectsTruncatedAndCorruptPng) {
  std::vector<std::uint8_t> samples(64 * 64);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = static_cast<std::uint8_t>(i * 7);
  std::vector<std::uint8_t> png = EncodePng(64, 64, PNG_FORMAT_GRAY, samples);
  png.resize(png.size() / 2);
  ExpectImageError(DecodeGreyImage(png), "PNG data is truncated or corrupt");
  ExpectImageError(DecodeGreyImage(std::vector<std::uint8_t>(png.begin(), png.begin() + 12)),
                   "PNG header is not readable");
}

}  // namespace
}  // namespace sceam
