#include "render/trajectory_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace roomslam {
namespace {

const Color kText{40, 40, 40}, kAxis{120, 120, 120}, kGrid{232, 232, 232};
const Color kEstimate{30, 90, 200}, kOdometry{235, 140, 30}, kTruth{90, 90, 90};

TextElement Text(Eigen::Vector2d at, std::string text, double size, Color color = kText,
                 TextElement::Anchor anchor = TextElement::Anchor::kStart, bool bold = false) {
  return {at, std::move(text), size, color, anchor, bold};
}

PolylineElement Line(std::vector<Eigen::Vector2d> points, Color color, double width, bool dashed = false) {
  PolylineElement e;
  e.points = std::move(points);
  e.stroke = {color, width, dashed};
  return e;
}

// A series line with more points than pixel columns, thinned to the first, lowest, highest and
// last point of each column in their order: the same line at the picture's resolution, with at
// most four points a column (x is non-decreasing along a series).
std::vector<Eigen::Vector2d> ThinToColumns(const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Eigen::Vector2d> thin;
  for (std::size_t begin = 0; begin < pixels.size();) {
    const double column = std::floor(pixels[begin].x());
    std::size_t end = begin, low = begin, high = begin;
    for (; end < pixels.size() && std::floor(pixels[end].x()) == column; ++end) {
      if (pixels[end].y() < pixels[low].y()) low = end;
      if (pixels[end].y() > pixels[high].y()) high = end;
    }
    std::size_t kept[4] = {begin, std::min(low, high), std::max(low, high), end - 1};
    for (int i = 0; i < 4; ++i) {
      if (i == 0 || kept[i] != kept[i - 1]) thin.push_back(pixels[kept[i]]);
    }
    begin = end;
  }
  return thin;
}

std::string Format(double value) {
  if (std::fabs(value) < 1e-9) return "0";
  char text[32];
  std::snprintf(text, sizeof(text), std::fabs(value) >= 100 ? "%.0f" : std::fabs(value) >= 10 ? "%.1f" : "%.2f", value);
  return text;
}

// A tick step of 1, 2 or 5 times a power of ten giving about `count` ticks over `range`.
double TickStep(double range, int count) {
  const double raw = range / std::max(1, count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) return m * power;
  }
  return 10 * power;
}

// A panel mapping data (x, y) into a pixel box; draws its axes, grid and tick labels.
struct Panel {
  double left, top, width, height;
  double x0, x1, y0, y1;
  Eigen::Vector2d operator()(double x, double y) const {
    return {left + (x - x0) / (x1 - x0) * width, top + height - (y - y0) / (y1 - y0) * height};
  }
  void Axes(Drawing* d, const std::string& x_label, const std::string& y_label) const {
    for (double x = std::ceil(x0 / TickStep(x1 - x0, 6)) * TickStep(x1 - x0, 6); x <= x1 + 1e-9; x += TickStep(x1 - x0, 6)) {
      d->elements.push_back(Line({(*this)(x, y0), (*this)(x, y1)}, kGrid, 1));
      d->elements.push_back(Text((*this)(x, y0) + Eigen::Vector2d(0, 15), Format(x), 11, kText, TextElement::Anchor::kMiddle));
    }
    for (double y = std::ceil(y0 / TickStep(y1 - y0, 4)) * TickStep(y1 - y0, 4); y <= y1 + 1e-9; y += TickStep(y1 - y0, 4)) {
      d->elements.push_back(Line({(*this)(x0, y), (*this)(x1, y)}, kGrid, 1));
      d->elements.push_back(Text((*this)(x0, y) + Eigen::Vector2d(-6, 4), Format(y), 11, kText, TextElement::Anchor::kEnd));
    }
    PolylineElement frame = Line({{left, top}, {left + width, top}, {left + width, top + height}, {left, top + height}}, kAxis, 1);
    frame.closed = true;
    d->elements.push_back(frame);
    d->elements.push_back(Text({left + width / 2, top + height + 32}, x_label, 12, kText, TextElement::Anchor::kMiddle));
    d->elements.push_back(Text({left, top - 8}, y_label, 12));
  }
};

void Legend(Drawing* d, double x, double y, const std::vector<std::pair<std::string, Color>>& entries) {
  for (const auto& [name, color] : entries) {
    d->elements.push_back(Line({{x, y}, {x + 24, y}}, color, 2.5));
    d->elements.push_back(Text({x + 30, y + 4}, name, 12));
    x += 42 + 7.0 * static_cast<double>(name.size());
  }
}

}  // namespace

Drawing BuildTrajectoryPlot(const AteResult& estimate, const AteResult* odometry, const std::string& title) {
  Drawing d;
  d.width = 900;
  d.height = 1040;
  d.elements.push_back(Text({24, 30}, title, 17, kText, TextElement::Anchor::kStart, true));
  char summary[200];
  std::snprintf(summary, sizeof(summary), "ATE RMSE %.4f m, mean %.4f m, median %.4f m, max %.4f m over %d poses",
                estimate.rmse, estimate.mean, estimate.median, estimate.max, estimate.matched);
  d.elements.push_back(Text({24, 50}, summary, 12, {90, 90, 90}));

  // Top: the aligned trajectories at one scale in x and y.
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  auto extend = [&](const std::vector<Eigen::Vector3d>& points) {
    for (const auto& p : points) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  };
  extend(estimate.groundtruth_positions);
  extend(estimate.aligned_positions);
  if (odometry) extend(odometry->aligned_positions);
  if (x0 > x1) x0 = y0 = -1, x1 = y1 = 1;
  const double span = std::max({x1 - x0, y1 - y0, 1.0}) * 1.05;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const Panel map{90, 80, 760, 620, cx - span * 760 / 620 / 2, cx + span * 760 / 620 / 2, cy - span / 2, cy + span / 2};
  map.Axes(&d, "x (m)", "y (m)");
  auto polyline = [&](const std::vector<Eigen::Vector3d>& points, Color color, double width, bool dashed) {
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& p : points) pixels.push_back(map(p.x(), p.y()));
    if (pixels.size() >= 2) d.elements.push_back(Line(std::move(pixels), color, width, dashed));
  };
  polyline(estimate.groundtruth_positions, kTruth, 1.8, true);
  if (odometry) polyline(odometry->aligned_positions, kOdometry, 1.4, false);
  polyline(estimate.aligned_positions, kEstimate, 2.0, false);
  std::vector<std::pair<std::string, Color>> entries = {{"ground truth", kTruth}, {"estimate", kEstimate}};
  if (odometry) entries.push_back({"odometry", kOdometry});
  Legend(&d, 90, 740, entries);

  // Bottom: the error over time.
  const double t0 = estimate.timestamps.empty() ? 0.0 : estimate.timestamps.front();
  const double t1 = estimate.timestamps.empty() ? 1.0 : std::max(estimate.timestamps.back(), t0 + 1e-3);
  double e1 = std::max(estimate.max, odometry ? odometry->max : 0.0);
  if (e1 <= 0) e1 = 1.0;
  const Panel errors{90, 790, 760, 190, 0.0, t1 - t0, 0.0, e1 * 1.1};
  errors.Axes(&d, "time (s)", "position error (m)");
  auto series = [&](const AteResult& r, Color color) {
    std::vector<Eigen::Vector2d> pixels;
    for (std::size_t k = 0; k < r.errors.size(); ++k) pixels.push_back(errors(r.timestamps[k] - t0, r.errors[k]));
    if (pixels.size() >= 2) d.elements.push_back(Line(ThinToColumns(pixels), color, 1.5));
  };
  if (odometry) series(*odometry, kOdometry);
  series(estimate, kEstimate);
  return d;
}

namespace {

// The chart's geometry: the panels' left edge and width, their tops and height, the x range.
struct ChartGeometry {
  bool compact;
  double left, width, top_a, top_b, height, x0, x1;
};

ChartGeometry ChartGeometryOf(const std::vector<double>& x, const LineChartLayout& layout) {
  ChartGeometry g;
  g.compact = layout.height < 500;
  g.left = g.compact ? 56 : 90;
  g.width = std::max(40.0, layout.width - g.left - (g.compact ? 16 : 50));
  const double top = g.compact ? 46 : 80, gap = g.compact ? 62 : 110, bottom = g.compact ? 44 : 90;
  g.height = std::max(20.0, (layout.height - top - gap - bottom) / 2);
  g.top_a = top;
  g.top_b = top + g.height + gap;
  g.x0 = std::isfinite(layout.x_min) ? layout.x_min : x.empty() ? 0.0 : x.front();
  g.x1 = std::isfinite(layout.x_max) ? layout.x_max : x.empty() ? 1.0 : x.back();
  g.x1 = std::max(g.x1, g.x0 + 1e-9);
  return g;
}

}  // namespace

Drawing BuildLineChart(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                       const std::vector<ChartSeries>& top, const std::string& top_label,
                       const std::vector<ChartSeries>& bottom, const std::string& bottom_label,
                       const LineChartLayout& layout) {
  const ChartGeometry g = ChartGeometryOf(x, layout);
  Drawing d;
  d.width = layout.width;
  d.height = layout.height;
  d.elements.push_back(Text({g.compact ? 12.0 : 24.0, g.compact ? 20.0 : 30.0}, title, g.compact ? 13 : 17, kText,
                            TextElement::Anchor::kStart, true));
  auto panel = [&](const std::vector<ChartSeries>& all, const std::string& label, double top_px) {
    double high = 0.0;
    for (const auto& s : all) {
      for (const double v : s.values) high = std::max(high, v);
    }
    if (high <= 0.0) high = 1.0;
    const Panel p{g.left, top_px, g.width, g.height, g.x0, g.x1, 0.0, high * 1.1};
    p.Axes(&d, x_label, label);
    std::vector<std::pair<std::string, Color>> entries;
    for (const auto& s : all) {
      std::vector<Eigen::Vector2d> pixels;
      for (std::size_t k = 0; k < s.values.size() && k < x.size(); ++k) pixels.push_back(p(x[k], s.values[k]));
      if (pixels.size() >= 2) d.elements.push_back(Line(ThinToColumns(pixels), s.color, 1.3));
      entries.push_back({s.name, s.color});
    }
    Legend(&d, g.left + (g.compact ? 0.3 : 530.0 / 860.0) * g.width, top_px - 8, entries);
    if (std::isfinite(layout.cursor_x) && layout.cursor_x >= g.x0 && layout.cursor_x <= g.x1) {
      d.elements.push_back(Line({p(layout.cursor_x, 0.0), p(layout.cursor_x, high * 1.1)}, kText, 1.5));
    }
  };
  panel(top, top_label, g.top_a);
  panel(bottom, bottom_label, g.top_b);
  return d;
}

double LineChartXAt(const std::vector<double>& x, const LineChartLayout& layout, double pixel_x) {
  const ChartGeometry g = ChartGeometryOf(x, layout);
  return std::clamp(g.x0 + (pixel_x - g.left) / g.width * (g.x1 - g.x0), g.x0, g.x1);
}

}  // namespace roomslam
