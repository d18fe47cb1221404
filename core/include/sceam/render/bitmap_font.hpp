#pragma once

#include <string_view>

#include <Eigen/Core>

#include "sceam/render/rgb_image.hpp"

namespace sceam {

// A 5 x 7 pixel font of ASCII letters, digits, space and . , : - + _ % / ( ), enough for
// goal numbers, scale bars, strategy names and chart axes without a font library. Other
// characters are drawn as blanks. The descenders of g, p, q and y hang one font pixel below
// the text's box.
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // glyph plus one column of spacing

// The text's size in image pixels at `scale`.
Eigen::Vector2i TextSize(std::string_view text, int scale);

// Paints `text` centred on `centre` (pixels from the top-left), clipped to the image.
void DrawText(RgbImage& image, std::string_view text, const Eigen::Vector2f& centre, Rgb colour,
              int scale);

}  // namespace sceam
