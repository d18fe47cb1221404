#include "sceam/render/bar_chart.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>

#include "png_test_util.hpp"
#include "sceam/render/palette.hpp"
#include "sceam/render/png_encoder.hpp"

namespace sceam {
namespace {

using testing::DecodePngRgb;

// Where one colour was painted: its bounding box, empty when it is nowhere.
struct Extent {
  int left = INT_MAX;
  int right = INT_MIN;
  int top = INT_MAX;
  int bottom = INT_MIN;
  bool empty() const { return left > right; }
  int height() const { return empty() ? 0 : bottom - top + 1; }
  int centre() const { return (left + right) / 2; }
};

Extent ExtentOf(const RgbImage& image, Rgb colour) {
  Extent extent;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (image.At(column, row) != colour) continue;
      extent.left = std::min(extent.left, column);
      extent.right = std::max(extent.right, column);
      extent.top = std::min(extent.top, row);
      extent.bottom = std::max(extent.bottom, row);
    }
  }
  return extent;
}

class BarChartTest : public ::testing::Test {
 protected:
  BarChartTest() {
    chart_.title = "Area explored";
    chart_.subtitle = "mean, whiskers +-1 std dev";
    chart_.y_label = "area %";
    chart_.bars = {{"sceam", 30.0, 25.0, 35.0},
                   {"nearest_frontier", 70.0, 60.0, 80.0},
                   {"hybrid50", 50.0, 48.0, 52.0}};
  }

  // Through PNG and back, as a reader of the bench's charts sees it.
  RgbImage Decoded(const BarChart& chart) {
    const Result<RgbImage> image = DrawBarChart(chart, options_);
    EXPECT_TRUE(image.ok()) << (image ? "" : image.error().ToString());
    if (!image) return {};
    RgbImage decoded = DecodePngRgb(EncodePng(*image));
    EXPECT_EQ(decoded.width, options_.width_px);
    EXPECT_EQ(decoded.height, options_.height_px);
    return decoded;
  }

  Extent BarExtent(const RgbImage& image, int index) {
    return ExtentOf(image, BarChartPalette::BarColour(index, static_cast<int>(chart_.bars.size())));
  }

  BarChart chart_;
  BarChartOptions options_;
};

TEST_F(BarChartTest, BarHeightsFollowTheValues) {
  const RgbImage image = Decoded(chart_);
  const Extent low = BarExtent(image, 0);
  const Extent high = BarExtent(image, 1);
  const Extent middle = BarExtent(image, 2);
  ASSERT_FALSE(low.empty());
  ASSERT_FALSE(high.empty());
  ASSERT_FALSE(middle.empty());
  EXPECT_GT(high.height(), middle.height());
  EXPECT_GT(middle.height(), low.height());
  // One scale for all bars, from one baseline.
  EXPECT_EQ(low.bottom, high.bottom);
  EXPECT_EQ(low.bottom, middle.bottom);
  const double pixels_per_unit = high.height() / 70.0;
  EXPECT_NEAR(low.height(), 30.0 * pixels_per_unit, 2.0);
  EXPECT_NEAR(middle.height(), 50.0 * pixels_per_unit, 2.0);
  // Left to right in the given order.
  EXPECT_LT(low.right, high.left);
  EXPECT_LT(high.right, middle.left);
}

TEST_F(BarChartTest, WhiskersReachTheSpread) {
  const RgbImage image = Decoded(chart_);
  const Extent high = BarExtent(image, 1);
  const Extent middle = BarExtent(image, 2);
  const double pixels_per_unit = high.height() / 70.0;
  // Ink runs up from the bar's top along its centre to the whisker's end.
  auto whisker_above = [&](const Extent& bar) {
    int row = bar.top - 1;
    while (row >= 0 && testing::ChannelDistance(image.At(bar.centre(), row), Palette::kInk) < 8) {
      --row;
    }
    return bar.top - 1 - row;
  };
  EXPECT_NEAR(whisker_above(high), 10.0 * pixels_per_unit, 3.0);
  EXPECT_NEAR(whisker_above(middle), 2.0 * pixels_per_unit, 3.0);
  EXPECT_GT(whisker_above(high), whisker_above(middle));
  // Inside the bar the whisker goes down to mean - spread: ink at the centre there.
  const int low_end = high.top + static_cast<int>(10.0 * pixels_per_unit);
  EXPECT_TRUE(testing::ColourNear(image.At(high.centre(), low_end - 3), Palette::kInk, 8));
  EXPECT_TRUE(testing::ColourNear(image.At(high.centre(), low_end + 5),
                                  BarChartPalette::BarColour(1, 3), 8));
}

TEST_F(BarChartTest, BackgroundWhereNothingIsDrawn) {
  const RgbImage image = Decoded(chart_);
  for (const auto& [column, row] :
       {std::pair{0, 0}, std::pair{image.width - 1, 0}, std::pair{0, image.height - 1},
        std::pair{image.width - 1, image.height - 1}}) {
    EXPECT_TRUE(testing::ColourNear(image.At(column, row), Palette::kBackground, 0))
        << column << "," << row;
  }
  // Between two bars, from above the tallest whisker down to the baseline: only
  // background and grid lines.
  const Extent first = BarExtent(image, 0);
  const Extent second = BarExtent(image, 1);
  const int gap = (first.right + second.left) / 2;
  int grid_rows = 0;
  for (int row = second.top - 40; row < second.bottom; ++row) {
    const Rgb pixel = image.At(gap, row);
    if (pixel == BarChartPalette::kGrid) {
      ++grid_rows;
    } else {
      EXPECT_TRUE(testing::ColourNear(pixel, Palette::kBackground, 0)) << "row " << row;
    }
  }
  EXPECT_GE(grid_rows, 2);
  // Above the lowest bar, beside its whisker and value, up to the plot's top.
  for (int row = second.top - 40; row < first.top; ++row) {
    const Rgb pixel = image.At(first.left + 1, row);
    EXPECT_TRUE(pixel == BarChartPalette::kGrid ||
                testing::ColourNear(pixel, Palette::kBackground, 0))
        << "row " << row;
  }
}

TEST_F(BarChartTest, MissingValueDrawsNoBar) {
  chart_.bars[1].value.reset();
  const RgbImage image = Decoded(chart_);
  EXPECT_TRUE(BarExtent(image, 1).empty());
  EXPECT_FALSE(BarExtent(image, 0).empty());
  EXPECT_FALSE(BarExtent(image, 2).empty());
}

TEST_F(BarChartTest, NarrowChartsStillDrawEveryBar) {
  options_ = {.width_px = 200, .height_px = 160};
  for (int i = 0; i < 4; ++i) chart_.bars.push_back({"information_greedy", 10.0 + i, {}, {}});
  const RgbImage image = Decoded(chart_);
  for (int i = 0; i < static_cast<int>(chart_.bars.size()); ++i) {
    EXPECT_FALSE(BarExtent(image, i).empty()) << "bar " << i;
  }
}

TEST(BarChartOptionsTest, RefusesSizesOutsideTheLimits) {
  EXPECT_EQ(DrawBarChart({}, {.width_px = 100, .height_px = 480}).error().field, "width_px");
  EXPECT_EQ(DrawBarChart({}, {.width_px = 800, .height_px = 5000}).error().field, "height_px");
  EXPECT_TRUE(DrawBarChart({}, {}).ok());
}

}  // namespace
}  // namespace sceam
