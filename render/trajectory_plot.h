#pragma once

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
Drawing BuildLineChart(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                       const std::vector<ChartSeries>& top, const std::string& top_label,
                       const std::vector<ChartSeries>& bottom, const std::string& bottom_label);

}  // namespace roomslam
