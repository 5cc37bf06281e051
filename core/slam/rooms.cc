#include "core/slam/rooms.h"

#include <cmath>
#include <numbers>

namespace roomslam {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

// A new virtual wall at distance `rho` from the robot, with robot-frame direction `theta`.
int AddVirtualWall(SlamMap* map, const Pose2& robot, double rho, double theta) {
  return map->AddWall(WallInWorldFrame({rho, theta}, robot), false);
}

// The position of a wall in a room's list, or -1.
int WallIndex(const Room& room, int wall) {
  for (int k = 0; k < 4; ++k) {
    if (room.walls[k] == wall) return k;
  }
  return -1;
}

}  // namespace

int CreateRoom(SlamMap* map, const Pose2& robot, int real_wall, const RoomOptions& options) {
  const WallLine seen = WallInRobotFrame(map->walls[real_wall].line, robot).Canonical();
  const double rho = std::max(options.min_virtual_distance_m, seen.rho);
  std::array<int, 4> walls{real_wall, -1, -1, -1};
  for (int l = 1; l <= 3; ++l) walls[l] = AddVirtualWall(map, robot, rho, seen.theta + l * kHalfPi);
  return map->AddRoom(walls);
}

int CreateVirtualRoom(SlamMap* map, const Pose2& robot, const RoomOptions& options) {
  std::array<int, 4> walls{};
  for (int l = 0; l < 4; ++l) {
    walls[l] = AddVirtualWall(map, robot, options.min_virtual_distance_m, l * kHalfPi);
  }
  return map->AddRoom(walls);
}

RoomChange DetectRoom(SlamMap* map, int current_room, const Pose2& previous, const Pose2& pose,
                      const RoomOptions& options) {
  RoomChange change;
  change.room = current_room;
  const Eigen::Vector2d a = previous.translation(), b = pose.translation();
  Room& room = map->rooms[current_room];
  for (int k = 0; k < 4; ++k) {
    Wall& wall = map->walls[room.walls[k]];
    const double inward_b = map->InwardDistance(room, k, b);  // negative: b is outside
    // A correction from the back-end can carry the robot past a virtual wall between two frames
    // without the step between them crossing it: beyond a virtual wall is outside all the same.
    if (!SegmentCrosses(wall.line, a, b) && (wall.real || inward_b >= 0.0)) continue;
    change.crossed_wall = wall.id;
    if (!wall.real) {
      // Push the virtual wall outward, far enough that the robot is inside again.
      const double shift = std::max(options.virtual_push_m, -inward_b + options.virtual_push_m);
      const double side = inward_b / wall.line.SignedDistance(b);  // +1 or -1: which side is in
      wall.line.rho -= side * shift;
      change.kind = RoomChange::Kind::kPushedVirtualWall;
      return change;
    }
    // Leaving across a real wall: into a known room that contains the pose (within the margin),
    // preferring one on the far side of this very wall, then the most central; else a new room.
    int best = -1;
    double best_score = -1e18;
    for (const Room& other : map->rooms) {
      if (other.id == current_room || other.merged_into >= 0) continue;
      const double margin = map->InsideMargin(other, b);
      if (margin < -options.outside_margin_m) continue;
      const int shared = WallIndex(other, wall.id);
      const double score = margin + (shared >= 0 ? 1e6 : 0.0);
      if (score > best_score) best_score = score, best = other.id;
    }
    if (best >= 0) {
      change.kind = RoomChange::Kind::kEnteredKnownRoom;
      change.room = best;
    } else {
      change.kind = RoomChange::Kind::kCreatedRoom;
      change.room = CreateRoom(map, pose, wall.id, options);
    }
    return change;
  }
  return change;
}

std::optional<std::pair<int, int>> CorridorWalls(const SlamMap& map, const Room& room,
                                                 const LoopClosureOptions& options) {
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const Wall& a = map.walls[room.walls[i]];
      const Wall& b = map.walls[room.walls[j]];
      if (!a.real || !b.real) continue;
      // Facing each other: normals anti-parallel in canonical form about the room centre.
      const WallLine la = a.line.Canonical(), lb = b.line.Canonical();
      const double parallel = std::min(AngleDistance(la.theta, lb.theta),
                                       AngleDistance(la.theta, lb.theta + std::numbers::pi));
      if (parallel > options.corridor_parallel_deg * kDegree) continue;
      // Width: distance of b's foot point from line a.
      const Eigen::Vector2d foot = lb.rho * lb.normal();
      if (std::fabs(la.SignedDistance(foot)) < options.corridor_max_width_m) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

}  // namespace roomslam
