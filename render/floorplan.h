#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/types/map_snapshot.h"
#include "render/drawing.h"

namespace roomslam {

// What a floor plan shows: the map and up to three trajectories, all in the map's frame.
struct FloorPlanInput {
  MapSnapshot map;
  std::vector<Eigen::Vector2d> estimate;     // the SLAM trajectory
  std::vector<Eigen::Vector2d> odometry;     // optional, drawn thin
  std::vector<Eigen::Vector2d> groundtruth;  // optional, aligned to the map frame by the caller
  std::string title;
};

struct FloorPlanStyle {
  double pixels_per_metre = 50.0;  // the fixed scale; reduced only to keep within max_size_px
  int margin_px = 40;
  int max_size_px = 4000;
  bool labels = true;
};

// The top-down drawing (docs: formats.md): real walls green, virtual walls red and dashed,
// room outlines and ids, objects as class-coloured markers with labels, trajectories, a scale
// bar and a legend.
Drawing BuildFloorPlan(const FloorPlanInput& input, const FloorPlanStyle& style = {});

// The pixel position of a world point in a drawing made by BuildFloorPlan (for tests).
struct FloorPlanFrame {
  double scale = 1.0;       // pixels per metre
  Eigen::Vector2d origin;   // world point drawn at pixel (0, 0)
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& world) const {
    return {(world.x() - origin.x()) * scale, (origin.y() - world.y()) * scale};
  }
};
FloorPlanFrame FloorPlanFrameOf(const FloorPlanInput& input, const FloorPlanStyle& style = {});

// floorplan.png and floorplan.svg side by side.
void WriteFloorPlan(const std::filesystem::path& png, const std::filesystem::path& svg,
                    const FloorPlanInput& input, const FloorPlanStyle& style = {});

}  // namespace roomslam
