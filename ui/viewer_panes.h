#pragma once

#include <vector>

#include "core/types/frame_record.h"
#include "render/drawing.h"
#include "render/floorplan.h"
#include "render/scene.h"
#include "render/trajectory_plot.h"

namespace roomslam {

// The viewer's panes beside the 3D scene, as drawings made to a pane's size: the floor plan of
// the shown frame, and the plot of the current room's graph size and back-end time per frame
// (the paper's Fig. 8) with a cursor at the shown frame.

struct PlanPane {
  Drawing drawing;
  FloorPlanFrame frame;  // to turn a click in it into a map point
};
// The map as it was at the shown frame, the trajectories up to it, the robot's position last.
PlanPane BuildPlanPane(const SceneFrame& scene, int width, int height);

struct PlotPane {
  Drawing drawing;
  LineChartLayout layout;
  std::vector<double> x;  // the frames plotted, to turn a click in it into a frame
};
// `records`: the processed frames', in order; the x axis spans the sequence's `frames` frames.
PlotPane BuildPlotPane(const std::vector<FrameRecord>& records, int frames, int cursor, int width, int height);
// The frame under a pixel column of the plot.
int PlotPaneFrameAt(const PlotPane& pane, double pixel_x);

}  // namespace roomslam
