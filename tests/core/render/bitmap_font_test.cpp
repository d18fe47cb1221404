#include "sceam/render/bitmap_font.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace sceam {
namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kPaper{255, 255, 255};

// The glyph's pixels as a string of '#' and '.', row by row, with one row under the
// text's box for descenders.
std::string Rendered(char character) {
  RgbImage image(kGlyphWidth, kGlyphHeight + 1, kPaper);
  DrawText(image, std::string(1, character), {kGlyphWidth / 2.0f, kGlyphHeight / 2.0f}, kInk, 1);
  std::string pixels;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      pixels += image.At(column, row) == kInk ? '#' : '.';
    }
  }
  return pixels;
}

TEST(BitmapFontTest, EveryAdvertisedCharacterHasItsOwnGlyph) {
  std::string characters = "0123456789.,:-+_%/()";
  for (char c = 'A'; c <= 'Z'; ++c) characters += c;
  for (char c = 'a'; c <= 'z'; ++c) characters += c;
  std::map<std::string, char> seen;
  for (char character : characters) {
    const std::string pixels = Rendered(character);
    EXPECT_NE(pixels.find('#'), std::string::npos) << "'" << character << "' is blank";
    const auto [where, inserted] = seen.emplace(pixels, character);
    EXPECT_TRUE(inserted) << "'" << character << "' looks like '" << where->second << "'";
  }
}

TEST(BitmapFontTest, UnknownCharactersAndSpaceAreBlank) {
  EXPECT_EQ(Rendered(' '), std::string(kGlyphWidth * (kGlyphHeight + 1), '.'));
  EXPECT_EQ(Rendered('~'), std::string(kGlyphWidth * (kGlyphHeight + 1), '.'));
}

TEST(BitmapFontTest, OnlyDescendersReachBelowTheBox) {
  auto below = [](char character) {
    return Rendered(character).substr(kGlyphWidth * kGlyphHeight).find('#') != std::string::npos;
  };
  for (char character : std::string("gpqy")) EXPECT_TRUE(below(character)) << character;
  for (char character : std::string("aAjx_9")) EXPECT_FALSE(below(character)) << character;
}

TEST(BitmapFontTest, TextSizeCountsGlyphsAndSpacing) {
  EXPECT_EQ(TextSize("nearest_frontier", 2),
            Eigen::Vector2i((16 * kGlyphAdvance - 1) * 2, kGlyphHeight * 2));
  EXPECT_EQ(TextSize("", 2), Eigen::Vector2i(0, 0));
}

}  // namespace
}  // namespace sceam
