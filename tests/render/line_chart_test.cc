#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "render/trajectory_plot.h"

namespace roomslam {
namespace {

const Color kSeriesColor{1, 2, 3};

// The series' line: the longest of its colour (the legend's sample is a short line of it too).
const PolylineElement* SeriesLine(const Drawing& drawing) {
  const PolylineElement* longest = nullptr;
  for (const DrawingElement& element : drawing.elements) {
    const auto* line = std::get_if<PolylineElement>(&element);
    const Color& c = line ? line->stroke.color : Color{};
    if (line && c.r == kSeriesColor.r && c.g == kSeriesColor.g && c.b == kSeriesColor.b &&
        (!longest || line->points.size() > longest->points.size())) {
      longest = line;
    }
  }
  return longest;
}

// A series of far more frames than the chart has pixel columns is drawn with at most four points
// a column, and keeps what a column shows: its first and last point, its peak and its trough.
TEST(LineChart, ASeriesLongerThanTheChartIsWideKeepsEachColumnsExtremes) {
  const int n = 20000, spike = 12345, dip = 4321;
  std::vector<double> x(n), values(n);
  for (int i = 0; i < n; ++i) {
    x[i] = i;
    values[i] = 5.0 + std::sin(0.01 * i);
  }
  values[spike] = 40.0;
  values[dip] = 0.0;
  LineChartLayout layout;
  layout.width = 500;
  layout.height = 400;
  layout.x_min = 0;
  layout.x_max = n - 1;
  const Drawing drawing = BuildLineChart("t", "frame", x, {{"series", values, kSeriesColor}}, "a", {}, "b", layout);
  const PolylineElement* line = SeriesLine(drawing);
  ASSERT_NE(line, nullptr);
  const std::vector<Eigen::Vector2d>& points = line->points;
  EXPECT_LE(points.size(), 4u * (layout.width + 1));
  EXPECT_GT(points.size(), 100u);
  // x never goes back, and no column holds more than four points.
  for (std::size_t i = 1; i < points.size(); ++i) ASSERT_GE(points[i].x(), points[i - 1].x());
  for (std::size_t i = 4; i < points.size(); ++i) {
    ASSERT_FALSE(std::floor(points[i].x()) == std::floor(points[i - 4].x())) << "column of point " << i;
  }
  // The spike is the highest point drawn (smallest y on the page), the dip the lowest, the ends are kept.
  const auto [low, high] = std::minmax_element(points.begin(), points.end(),
                                               [](const auto& a, const auto& b) { return a.y() < b.y(); });
  const double spike_y = low->y(), dip_y = high->y();
  const Drawing one = BuildLineChart("t", "frame", {0.0, double(n - 1), double(spike), double(dip)},
                                     {{"series", {values[0], values[n - 1], 40.0, 0.0}, kSeriesColor}}, "a", {}, "b",
                                     layout);
  ASSERT_NE(SeriesLine(one), nullptr);
  const auto reference = SeriesLine(one)->points;  // the same panel, four points
  EXPECT_NEAR(spike_y, reference[2].y(), 1e-9);
  EXPECT_NEAR(dip_y, reference[3].y(), 1e-9);
  EXPECT_NEAR((points.front() - reference[0]).norm(), 0.0, 1e-9);
  EXPECT_NEAR((points.back() - reference[1]).norm(), 0.0, 1e-9);
}

// A short series is drawn point for point.
TEST(LineChart, ASeriesShorterThanTheChartIsWideIsDrawnWhole) {
  std::vector<double> x, values;
  for (int i = 0; i < 50; ++i) x.push_back(i), values.push_back(i % 7);
  const Drawing drawing = BuildLineChart("t", "frame", x, {{"series", values, kSeriesColor}}, "a", {}, "b", {});
  ASSERT_NE(SeriesLine(drawing), nullptr);
  EXPECT_EQ(SeriesLine(drawing)->points.size(), 50u);
}

}  // namespace
}  // namespace roomslam
