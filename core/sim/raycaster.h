#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"
#include "core/io/sensor.h"
#include "core/io/world.h"

namespace roomslam {

// What the simulated camera sees from one pose, before sensor noise.
struct RaycastImage {
  enum Surface : std::uint8_t { kNothing, kFloor, kCeiling, kWall, kObject };
  int width = 0, height = 0;
  std::vector<float> depth;          // metres along the optical axis; 0 = nothing, or glass
  std::vector<std::uint8_t> rgb;     // 3 bytes per pixel
  std::vector<std::int32_t> object;  // index of the box seen (World::objects, then the movers), or -1
  std::vector<std::uint8_t> surface; // what the ray met
  std::vector<float> incidence;      // cosine of the angle between the ray and the surface normal
};

// Casts one ray per pixel against the world's walls (vertical rectangles), the object boxes, the
// floor (z = 0) and a ceiling at the tallest wall's height, for a camera mounted in any
// orientation (pitched, rolled). Every surface but the floor and ceiling is a vertical prism, so
// which prisms a ray can meet depends only on its bearing in the floor plane: each frame sorts the
// prisms into bins of bearing first, and each pixel tests only its bin's few. A 640x480 frame
// takes about 10 ms on one core.
class Raycaster {
 public:
  Raycaster(const World& world, const SensorSetup& sensor);

  // `movers`: boxes that are there for this frame only (people walking); their pixels carry the
  // object index World::objects.size() + their index.
  void Render(const Pose2& base, RaycastImage* image, const std::vector<WorldObject>& movers = {}) const;

 private:
  struct Prism {  // a wall (zero thickness) or an object's box footprint, extruded upwards
    Eigen::Vector2d center = Eigen::Vector2d::Zero(), half_extent = Eigen::Vector2d::Zero();
    Eigen::Matrix2d world_to_box = Eigen::Matrix2d::Identity();  // rotation into the box frame
    double height = 0.0;
    bool glass = false;
    int object = -1;         // index into World::objects, -1 for a wall
    Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // walls only
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();                              // walls only, unit
    std::uint8_t color[3] = {0, 0, 0};
  };

  struct SurfaceHit;  // the first surface a pixel's ray meets
  struct Seen;        // a prism as seen from one camera position
  struct View;        // all of them, binned by bearing

  static Prism BoxPrism(const WorldObject& object, int index);
  // The prisms' per-frame constants, and for each bin of bearing from `origin` the prisms a ray
  // of that bearing can meet, nearest first: the world's and this frame's `extra` ones.
  void Prepare(const Eigen::Vector2d& origin, const std::vector<Prism>& extra, View* view) const;
  // Where the ray origin + t direction (t = depth along the optical axis) first meets the prism
  // between the floor and its top, if before `first->t`: updates `first`.
  void Intersect(const Seen& seen, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                 SurfaceHit* first) const;

  SensorSetup sensor_;
  double ceiling_ = 2.5;
  std::vector<Prism> prisms_;
  int movers_from_ = 0;  // the object index of the first mover
};

}  // namespace roomslam
