#include "sceam/render/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "sceam/render/bitmap_font.hpp"
#include "sceam/render/colormap.hpp"
#include "sceam/render/palette.hpp"

namespace sceam {
namespace {

constexpr int kMinChartWidth = 200;
constexpr int kMinChartHeight = 160;
constexpr int kPad = 8;
constexpr int kLabelGap = 6;

void FillRect(RgbImage& image, int left, int top, int right, int bottom, Rgb colour) {
  for (int row = std::max(top, 0); row <= std::min(bottom, image.height - 1); ++row) {
    for (int column = std::max(left, 0); column <= std::min(right, image.width - 1); ++column) {
      image.Set(column, row, colour);
    }
  }
}

std::string Format(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 9), value);
  // "-0.0" reads as a negative value that is not there.
  std::string result = text;
  if (result.starts_with('-') && result.find_first_not_of("-0.") == std::string::npos) {
    result.erase(0, 1);
  }
  return result;
}

int TextWidth(const std::string& text, int scale) { return TextSize(text, scale).x(); }

// The text with its left edge at `left`, vertically centred on `centre_row`.
void DrawTextFrom(RgbImage& image, const std::string& text, float left, float centre_row,
                  Rgb colour, int scale) {
  DrawText(image, text, {left + TextWidth(text, scale) / 2.0f, centre_row}, colour, scale);
}

// 1, 2 or 5 times a power of ten, the first at least `raw`.
double NiceStep(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  return nice * power;
}

struct Axis {
  double min = 0.0;
  double max = 1.0;
  double step = 0.2;
  int decimals = 1;
};

Axis ValueAxis(const std::vector<Bar>& bars) {
  double lowest = 0.0;
  double highest = 0.0;
  auto include = [&](const std::optional<double>& value) {
    if (!value || !std::isfinite(*value)) return;
    lowest = std::min(lowest, *value);
    highest = std::max(highest, *value);
  };
  for (const Bar& bar : bars) {
    include(bar.value);
    include(bar.low);
    include(bar.high);
  }
  if (highest - lowest <= 0.0) highest = lowest + 1.0;
  Axis axis;
  axis.step = NiceStep((highest - lowest) / 5.0);
  axis.min = std::floor(lowest / axis.step + 1e-9) * axis.step;
  axis.max = std::ceil(highest / axis.step - 1e-9) * axis.step;
  axis.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(axis.step) + 1e-9)));
  return axis;
}

bool Finite(const std::optional<double>& value) { return value && std::isfinite(*value); }

}  // namespace

Rgb BarChartPalette::BarColour(int index, int count) {
  return Viridis(count <= 1 ? 0.35 : 0.8 * index / (count - 1));
}

Result<BarChartOptions> Validated(const BarChartOptions& options) {
  if (options.width_px < kMinChartWidth || options.width_px > kMaxRenderSide) {
    return InputError{"width_px", "must be between " + std::to_string(kMinChartWidth) + " and " +
                                      std::to_string(kMaxRenderSide) + " pixels, got " +
                                      std::to_string(options.width_px)};
  }
  if (options.height_px < kMinChartHeight || options.height_px > kMaxRenderSide) {
    return InputError{"height_px", "must be between " + std::to_string(kMinChartHeight) + " and " +
                                       std::to_string(kMaxRenderSide) + " pixels, got " +
                                       std::to_string(options.height_px)};
  }
  return options;
}

Result<RgbImage> DrawBarChart(const BarChart& chart, const BarChartOptions& options) {
  if (Result<BarChartOptions> valid = Validated(options); !valid) return valid.error();
  const int width = options.width_px;
  const int height = options.height_px;
  RgbImage image(width, height, Palette::kBackground);
  const Rgb ink = Palette::kInk;
  const int text_scale = (width >= 480 && height >= 320) ? 2 : 1;
  const int text_height = kGlyphHeight * text_scale;

  // Header: title, subtitle, the unit above the value axis.
  int row = kPad;
  const int title_scale = TextWidth(chart.title, 2) <= width - 2 * kPad ? 2 : 1;
  if (!chart.title.empty()) {
    DrawText(image, chart.title, {width / 2.0f, row + kGlyphHeight * title_scale / 2.0f}, ink,
             title_scale);
    row += kGlyphHeight * title_scale + kLabelGap;
  }
  if (!chart.subtitle.empty()) {
    DrawText(image, chart.subtitle, {width / 2.0f, row + kGlyphHeight / 2.0f}, ink, 1);
    row += kGlyphHeight + kLabelGap;
  }
  const int y_label_row = row;
  if (!chart.y_label.empty()) row += text_height + kLabelGap;

  const Axis axis = ValueAxis(chart.bars);
  const int tick_count = static_cast<int>(std::lround((axis.max - axis.min) / axis.step));
  int tick_width = 0;
  for (int k = 0; k <= tick_count; ++k) {
    tick_width = std::max(tick_width,
                          TextWidth(Format(axis.min + k * axis.step, axis.decimals), text_scale));
  }
  const int plot_left = kPad + tick_width + kLabelGap;
  const int plot_right = width - kPad - 4;
  const int count = std::max<int>(1, static_cast<int>(chart.bars.size()));
  const double slot = static_cast<double>(plot_right - plot_left) / count;

  // Labels: the largest scale at which every bar's label fits its slot, in one row or in
  // two staggered rows (each label then has two slots' width), and every value fits one.
  int widest_label = 0;
  int widest_value = TextWidth("n/a", 1);
  for (const Bar& bar : chart.bars) {
    widest_label = std::max(widest_label, TextWidth(bar.label, 1));
    if (Finite(bar.value)) {
      widest_value = std::max(widest_value, TextWidth(Format(*bar.value, chart.decimals), 1));
    }
  }
  int label_scale = 1;
  int label_rows = 2;
  for (const auto& [scale, rows] : {std::pair{2, 1}, std::pair{2, 2}, std::pair{1, 1}}) {
    if (scale > text_scale) continue;
    if (scale * widest_label <= rows * slot - 4 && scale * widest_value <= slot - 4) {
      label_scale = scale;
      label_rows = rows;
      break;
    }
  }
  const int label_height = kGlyphHeight * label_scale;
  // Room above the axis top for the value printed over the tallest bar.
  const int plot_top = row + label_height + kLabelGap;
  const int plot_bottom = height - kPad - label_rows * (label_height + kLabelGap);
  if (plot_bottom - plot_top < 20) {
    return InputError{"height_px", "leaves no room for the bars under the title and labels"};
  }

  auto row_of = [&](double value) {
    const double t = (value - axis.min) / (axis.max - axis.min);
    return static_cast<int>(std::lround(plot_bottom - t * (plot_bottom - plot_top)));
  };

  for (int k = 0; k <= tick_count; ++k) {
    const double value = axis.min + k * axis.step;
    const int tick_row = row_of(value);
    FillRect(image, plot_left, tick_row, plot_right, tick_row, BarChartPalette::kGrid);
    const std::string text = Format(value, axis.decimals);
    DrawText(
        image, text,
        {plot_left - kLabelGap - TextWidth(text, text_scale) / 2.0f, static_cast<float>(tick_row)},
        ink, text_scale);
  }
  if (!chart.y_label.empty()) {
    DrawTextFrom(image, chart.y_label, kPad, y_label_row + text_height / 2.0f, ink, text_scale);
  }

  const int zero_row = row_of(0.0);
  const int bar_width = std::clamp(static_cast<int>(slot * 0.6), 1, 120);
  const int whisker_width = bar_width >= 12 ? 2 : 1;
  for (int i = 0; i < static_cast<int>(chart.bars.size()); ++i) {
    const Bar& bar = chart.bars[i];
    const int centre = static_cast<int>(std::lround(plot_left + (i + 0.5) * slot));
    const int left = centre - bar_width / 2;
    int top = zero_row;
    if (Finite(bar.value)) {
      const int value_row = row_of(*bar.value);
      // The zero line is drawn over the bar's foot afterwards.
      if (value_row < zero_row) {
        FillRect(image, left, value_row, left + bar_width - 1, zero_row - 1,
                 BarChartPalette::BarColour(i, count));
      } else if (value_row > zero_row) {
        FillRect(image, left, zero_row + 1, left + bar_width - 1, value_row,
                 BarChartPalette::BarColour(i, count));
      }
      top = std::min(top, value_row);
      if (Finite(bar.low) && Finite(bar.high)) {
        const int high_row = row_of(std::max(*bar.low, *bar.high));
        const int low_row = row_of(std::min(*bar.low, *bar.high));
        const int half = whisker_width / 2;
        const int cap = std::max(2, bar_width / 4);
        FillRect(image, centre - half, high_row, centre - half + whisker_width - 1, low_row, ink);
        FillRect(image, centre - cap, high_row, centre + cap, high_row + whisker_width - 1, ink);
        FillRect(image, centre - cap, low_row - whisker_width + 1, centre + cap, low_row, ink);
        top = std::min(top, high_row);
      }
    }
    const std::string value_text = Finite(bar.value) ? Format(*bar.value, chart.decimals) : "n/a";
    DrawText(image, value_text, {static_cast<float>(centre), top - 4 - label_height / 2.0f}, ink,
             label_scale);
    const int label_row = plot_bottom + kLabelGap + (i % label_rows) * (label_height + kLabelGap);
    DrawText(image, bar.label, {static_cast<float>(centre), label_row + label_height / 2.0f}, ink,
             label_scale);
  }

  FillRect(image, plot_left - 1, plot_top, plot_left, plot_bottom, ink);
  FillRect(image, plot_left, zero_row, plot_right, zero_row, ink);
  return image;
}

}  // namespace sceam
