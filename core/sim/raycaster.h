#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"
#include "core/io/sensor.h"
#include "core/io/world.h"

namespace roomslam {

// What the simulated camera sees from one pose, before sensor noise.
struct RaycastImage {
  int width = 0, height = 0;
  std::vector<float> depth;          // metres along the optical axis; 0 = nothing, or glass
  std::vector<std::uint8_t> rgb;     // 3 bytes per pixel
  std::vector<std::int32_t> object;  // index into World::objects of the surface seen, or -1
};

// Casts one ray per pixel against the world's walls (vertical rectangles), the object boxes, the
// floor (z = 0) and a ceiling at the tallest wall's height. Walls are vertical and the optical
// axis is level, so every pixel of an image column shares one horizontal ray: the intersections
// are found once per column and each pixel only picks the first surface at its height. This keeps
// a 640x480 frame to a few milliseconds.
class Raycaster {
 public:
  // Throws InputError when the camera is not level and upright (the simulator's mounting).
  Raycaster(const World& world, const SensorSetup& sensor);

  void Render(const Pose2& base, RaycastImage* image) const;

 private:
  struct Prism {  // a wall (zero thickness) or an object's box footprint, extruded upwards
    Eigen::Vector2d center = Eigen::Vector2d::Zero(), half_extent = Eigen::Vector2d::Zero();
    Eigen::Matrix2d world_to_box = Eigen::Matrix2d::Identity();  // rotation into the box frame
    double height = 0.0;
    bool glass = false;
    int object = -1;         // index into World::objects, -1 for a wall
    Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // walls only
    std::uint8_t color[3] = {0, 0, 0};
  };

  struct ColumnHit;   // a ray's passage through one prism along an image column
  struct SurfaceHit;  // the first surface a pixel's ray meets

  // The prisms the horizontal ray of one image column passes, nearest entry first.
  void CastColumn(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                  std::vector<ColumnHit>* hits) const;
  // The first surface at a pixel's height along the column, or the floor or ceiling (surface
  // nullptr) at t_plane.
  SurfaceHit FirstSurface(const std::vector<ColumnHit>& hits, double camera_z, double slope,
                          double t_plane) const;

  SensorSetup sensor_;
  double ceiling_ = 2.5;
  std::vector<Prism> prisms_;
};

}  // namespace roomslam
