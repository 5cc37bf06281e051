#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  // Drawn in the building's frame: the map turned so that its dominant wall direction runs
  // along the page (FloorPlanAngle); false draws the map frame as it is.
  bool square_to_walls = true;
  // A page of this size (both set): the map scaled to fit it, centred, whatever its extent (the
  // viewer's plan pane). 0 sizes the page to the map at pixels_per_metre.
  int page_width_px = 0, page_height_px = 0;
  bool legend = true;  // false keeps the scale bar only
};

// The dominant direction of the map's walls, in (-pi/4, pi/4]: the length-weighted mean of the
// real walls' seen pieces (free walls included), directions taken modulo 90 degrees. 0 for a map
// with no seen wall.
double FloorPlanAngle(const MapSnapshot& map);

// The top-down drawing (docs: formats.md): real walls green, virtual walls red and dashed,
// room outlines and ids, objects as class-coloured markers with labels, trajectories, a scale
// bar and a legend.
Drawing BuildFloorPlan(const FloorPlanInput& input, const FloorPlanStyle& style = {});

// The pixel position of a world point in a drawing made by BuildFloorPlan, and back.
struct FloorPlanFrame {
  double scale = 1.0;       // pixels per metre
  double angle = 0.0;       // the map turned by -angle onto the page (FloorPlanAngle)
  Eigen::Vector2d origin;   // page point (the map turned) drawn at pixel (0, 0)
  Eigen::Vector2d ToPage(const Eigen::Vector2d& world) const {
    return Eigen::Rotation2Dd(-angle) * world;
  }
  Eigen::Vector2d PageToPixel(const Eigen::Vector2d& page) const {
    return {(page.x() - origin.x()) * scale, (origin.y() - page.y()) * scale};
  }
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& world) const { return PageToPixel(ToPage(world)); }
  // The map point drawn at a pixel: ToPixel's inverse.
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& pixel) const {
    return Eigen::Rotation2Dd(angle) * Eigen::Vector2d(origin.x() + pixel.x() / scale, origin.y() - pixel.y() / scale);
  }
};
FloorPlanFrame FloorPlanFrameOf(const FloorPlanInput& input, const FloorPlanStyle& style = {});

// floorplan.png and floorplan.svg side by side.
void WriteFloorPlan(const std::filesystem::path& png, const std::filesystem::path& svg,
                    const FloorPlanInput& input, const FloorPlanStyle& style = {});

}  // namespace roomslam
