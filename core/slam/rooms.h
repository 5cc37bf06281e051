#pragma once

#include <optional>

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/slam/slam_map.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// Room detection and creation (paper, Section III-F).

// createRoom: one real wall (an existing wall id) and three virtual walls at
// max(min_virtual_distance, rho) from the robot, at right angles, forming a rectangle around it.
int CreateRoom(SlamMap* map, const Pose2& robot, int real_wall, const RoomOptions& options);
// The first room when no wall is seen: four virtual walls around the robot.
int CreateVirtualRoom(SlamMap* map, const Pose2& robot, const RoomOptions& options);

struct RoomChange {
  enum class Kind { kStayed, kPushedVirtualWall, kEnteredKnownRoom, kCreatedRoom };
  Kind kind = Kind::kStayed;
  int room = -1;          // the room the robot is in now
  int crossed_wall = -1;  // the wall whose line the path crossed
};

// DetectRoom: the path between two consecutive poses is tested against the current room's
// walls. Crossing a virtual wall pushes it outward and the robot stays; crossing a real wall
// leaves the room, into a known room whose polygon contains the pose (preferring the room on the
// far side of the same wall), else into a new room made with that wall.
RoomChange DetectRoom(SlamMap* map, int current_room, const Pose2& previous, const Pose2& pose,
                      const RoomOptions& options);

// Paper, Section III-H: two real, (near) parallel walls facing each other less than
// corridor_max_width apart. Returns the indices (in the room) of the pair.
std::optional<std::pair<int, int>> CorridorWalls(const SlamMap& map, const Room& room,
                                                 const LoopClosureOptions& options);

}  // namespace roomslam
