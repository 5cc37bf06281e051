#include "ui/viewer_panes.h"

#include <algorithm>
#include <cmath>

namespace roomslam {

PlanPane BuildPlanPane(const SceneFrame& scene, int width, int height) {
  FloorPlanInput input;
  input.map = scene.map;
  input.estimate = scene.estimate;
  input.odometry = scene.odometry;
  input.groundtruth = scene.groundtruth;
  input.title = "floor plan, frame " + std::to_string(scene.hud.frame);
  FloorPlanStyle style;
  style.page_width_px = std::max(width, 64);
  style.page_height_px = std::max(height, 64);
  style.margin_px = 12;
  style.legend = false;
  PlanPane pane{BuildFloorPlan(input, style), FloorPlanFrameOf(input, style)};
  // What the inspector highlights, over the plan as over the 3D scene.
  const SceneInspection& inspection = scene.inspection;
  const Color highlight{217, 26, 191};
  auto line = [&](const std::vector<Eigen::Vector2d>& points, double stroke_px) {
    PolylineElement e;
    for (const Eigen::Vector2d& p : points) e.points.push_back(pane.frame.ToPixel(p));
    e.stroke = {highlight, stroke_px, false};
    pane.drawing.elements.push_back(std::move(e));
  };
  for (const auto& segment : inspection.segments) line({segment[0], segment[1]}, 5.0);
  for (const auto& e : inspection.ellipses) line(CovarianceEllipse(e.centre, e.covariance), 1.8);
  for (const Eigen::Vector2d& p : inspection.poses) {
    pane.drawing.elements.push_back(CircleElement{pane.frame.ToPixel(p), 2.5, highlight, {highlight, 0.0}});
  }
  return pane;
}

PlotPane BuildPlotPane(const std::vector<FrameRecord>& records, int frames, int cursor, int width, int height) {
  PlotPane pane;
  std::vector<double> nodes, edges, backend, frontend;
  for (const FrameRecord& r : records) {
    pane.x.push_back(r.frame);
    nodes.push_back(r.nodes);
    edges.push_back(r.edges);
    backend.push_back(r.backend_ms);
    frontend.push_back(r.frontend_ms);
  }
  pane.layout.width = std::max(width, 64);
  pane.layout.height = std::max(height, 64);
  pane.layout.x_min = 0.0;
  pane.layout.x_max = std::max(1, frames - 1);
  pane.layout.cursor_x = cursor;
  pane.drawing = BuildLineChart("current room's graph, per frame", "frame", pane.x,
                                {{"nodes", nodes, {30, 90, 200}}, {"edges", edges, {20, 150, 60}}}, "graph size",
                                {{"back-end ms", backend, {215, 40, 40}}, {"front-end ms", frontend, {150, 150, 150}}},
                                "milliseconds", pane.layout);
  return pane;
}

int PlotPaneFrameAt(const PlotPane& pane, double pixel_x) {
  return static_cast<int>(std::lround(LineChartXAt(pane.x, pane.layout, pixel_x)));
}

}  // namespace roomslam
