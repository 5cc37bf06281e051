#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/eval/trajectory_error.h"
#include "render/drawing.h"

namespace roomslam {

// The picture of an evaluation: the estimate aligned onto the ground truth (and the odometry,
// aligned the same way, when given), seen from above, and the position error over time.
Drawing BuildTrajectoryPlot(const AteResult& estimate, const AteResult* odometry, const std::string& title);

// A line chart of columns over a shared x axis (for stats.csv: the paper's Fig. 8).
struct ChartSeries {
  std::string name;
  std::vector<double> values;
  Color color;
};
struct LineChartLayout {
  int width = 1000, height = 760;  // pixels; below 500 high, smaller type and margins
  // The x axis's range; NaN: the data's.
  double x_min = std::numeric_limits<double>::quiet_NaN(), x_max = std::numeric_limits<double>::quiet_NaN();
  double cursor_x = std::numeric_limits<double>::quiet_NaN();  // a vertical line across both panels
};
Drawing BuildLineChart(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                       const std::vector<ChartSeries>& top, const std::string& top_label,
                       const std::vector<ChartSeries>& bottom, const std::string& bottom_label,
                       const LineChartLayout& layout = {});

// Where the chart's panels are: the x value drawn at a pixel column, for a click on the chart.
double LineChartXAt(const std::vector<double>& x, const LineChartLayout& layout, double pixel_x);

}  // namespace roomslam
