#include "ui/viewer_inspector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/polygon.h"
#include "core/eval/map_evaluation.h"

namespace roomslam {
namespace {

MapPick Picked(MapPick::Kind kind, int id, int room, const Eigen::Vector2d& a = Eigen::Vector2d::Zero(),
               const Eigen::Vector2d& b = Eigen::Vector2d::Zero()) {
  MapPick pick;
  pick.kind = kind;
  pick.id = id;
  pick.room = room;
  pick.segment = {a, b};
  return pick;
}

}  // namespace

MapPick PickInMap(const MapSnapshot& map, const Eigen::Vector2d& point, const Eigen::Vector2d* robot) {
  MapPick pick;
  if (robot && (*robot - point).norm() <= 0.35) {
    pick.kind = MapPick::Kind::kRobot;
    return pick;
  }
  double best = 0.4;
  for (const ObjectSnapshot& object : map.objects) {
    const double d = (object.position - point).norm();
    if (d <= best) best = d, pick = Picked(MapPick::Kind::kObject, object.id, object.room);
  }
  if (pick.kind != MapPick::Kind::kNone) return pick;
  best = 0.15;
  for (const RoomSnapshot& room : map.rooms) {
    for (int k = 0; k < 4; ++k) {
      // Wall k runs from corner k-1 to corner k.
      const Eigen::Vector2d& a = room.polygon[(k + 3) % 4];
      const Eigen::Vector2d& b = room.polygon[k];
      const double d = SegmentDistance(point, a, b);
      if (d <= best) best = d, pick = Picked(MapPick::Kind::kWall, room.walls[k].id, room.id, a, b);
    }
  }
  for (const FreeWallSnapshot& wall : map.free_walls) {
    const double d = SegmentDistance(point, wall.from, wall.to);
    if (d <= best) best = d, pick = Picked(MapPick::Kind::kFreeWall, wall.id, wall.room, wall.from, wall.to);
  }
  if (pick.kind != MapPick::Kind::kNone) return pick;
  for (const RoomSnapshot& room : map.rooms) {
    if (PolygonContains({room.polygon.begin(), room.polygon.end()}, point)) {
      return Picked(MapPick::Kind::kRoom, room.id, room.id);
    }
  }
  return pick;
}

MapPick PickAlongRay(const MapSnapshot& map, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     const Eigen::Vector2d* robot) {
  // Objects first: the box's centre (0.25 m up) nearest the ray, within 0.3 m of it.
  double nearest_along = std::numeric_limits<double>::infinity();
  MapPick pick;
  for (const ObjectSnapshot& object : map.objects) {
    const Eigen::Vector3d centre(object.position.x(), object.position.y(), 0.25);
    const double along = (centre - origin).dot(direction);
    if (along <= 0.0) continue;
    if ((origin + along * direction - centre).norm() <= 0.3 && along < nearest_along) {
      nearest_along = along;
      pick = Picked(MapPick::Kind::kObject, object.id, object.room);
    }
  }
  if (pick.kind != MapPick::Kind::kNone) return pick;
  if (std::fabs(direction.z()) < 1e-9) return pick;
  const double t = -origin.z() / direction.z();  // where it meets the floor
  if (t <= 0.0) return pick;
  const Eigen::Vector3d floor = origin + t * direction;
  return PickInMap(map, floor.head<2>(), robot);
}

}  // namespace roomslam
