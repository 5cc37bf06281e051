#pragma once

#include <Eigen/Core>
#include <array>

#include "core/types/map_snapshot.h"

namespace roomslam {

// What a click picked in the map: an object, a room's side (a wall, real or virtual), a free
// wall, a room, or the robot.
struct MapPick {
  enum class Kind { kNone, kObject, kWall, kFreeWall, kRoom, kRobot };
  Kind kind = Kind::kNone;
  int id = -1;    // the object's, wall's or room's id
  int room = -1;  // the room whose side a wall is, a free wall's room
  std::array<Eigen::Vector2d, 2> segment{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // a wall, as drawn
};

// A point of the floor (map frame): the robot within 0.35 m, else the nearest object within
// 0.4 m, else the nearest room side or free wall within 0.15 m, else the room holding it.
MapPick PickInMap(const MapSnapshot& map, const Eigen::Vector2d& point, const Eigen::Vector2d* robot = nullptr);

// A ray of the 3D view (map frame, z up): an object whose box (0.5 m cubes standing on the floor,
// as the scene draws them) the ray passes within 0.3 m of, the nearest along the ray; else what
// PickInMap finds where the ray meets the floor.
MapPick PickAlongRay(const MapSnapshot& map, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     const Eigen::Vector2d* robot = nullptr);

}  // namespace roomslam
