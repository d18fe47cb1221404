#pragma once

// Bar charts drawn straight into an RgbImage (flat rectangles and text need no GL), for
// summaries such as the simulator's bench tables.

#include <optional>
#include <string>
#include <vector>

#include "sceam/common/result.hpp"
#include "sceam/render/rgb_image.hpp"

namespace sceam {

struct Bar {
  std::string label;
  std::optional<double> value;  // none: the slot shows "n/a" and no bar
  // The whisker's ends in the value's unit (e.g. mean -+ standard deviation, or min and
  // max); none: no whisker.
  std::optional<double> low;
  std::optional<double> high;
};

struct BarChart {
  std::string title;
  std::string subtitle;  // one line under the title, may be empty
  std::string y_label;   // the unit, written above the value axis
  int decimals = 1;      // of the value printed over each bar
  std::vector<Bar> bars;
};

struct BarChartOptions {
  int width_px = 800;
  int height_px = 480;
};

// Fields named as in BarChartOptions; at least 200 x 160 so that the axes and labels fit.
Result<BarChartOptions> Validated(const BarChartOptions& options);

// The chart's colours, public so that tests can find what was drawn.
struct BarChartPalette {
  static constexpr Rgb kGrid{221, 225, 234};
  // Bar i of n has colour BarColour(i, n): viridis without its yellow end, which would
  // vanish on the light background.
  static Rgb BarColour(int index, int count);
};

// Bars left to right in the given order over a value axis from min(0, lowest) to a round
// number above the highest bar or whisker, with horizontal grid lines at round values.
// Labels are written at the largest text size at which all of them fit their slots, in two
// staggered rows when one row does not fit. Background and ink as in Palette.
Result<RgbImage> DrawBarChart(const BarChart& chart, const BarChartOptions& options);

}  // namespace sceam
