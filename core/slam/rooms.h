#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/slam/slam_map.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// Room detection and creation (paper, Section III-F).

// Two walls this close to parallel stand for the same direction of a room: a free wall that
// may take a side, a wall that may take a face's place.
inline constexpr double kParallelRad = 10.0 * kDegree;

// createRoom: one real wall (an existing wall id) and three virtual walls at
// max(min_virtual_distance, rho) from the robot, at right angles, forming a rectangle around it.
// A real wall more than off_axis_deg off the map's dominant directions does not turn the room:
// the room is then four virtual walls along the dominant directions (the one towards the wall
// at its distance) and the wall is kept as a free wall of the room. Not in the paper.
int CreateRoom(SlamMap* map, const Pose2& robot, int real_wall, const RoomOptions& options);
// A room of four virtual walls around the robot (the first room when no wall is seen), along
// the map's dominant directions once it has seen walls.
int CreateVirtualRoom(SlamMap* map, const Pose2& robot, const RoomOptions& options);

struct RoomChange {
  enum class Kind { kStayed, kPushedVirtualWall, kSetAsideWall, kEnteredKnownRoom, kCreatedRoom };
  Kind kind = Kind::kStayed;
  int room = -1;          // the room the robot is in now
  int crossed_wall = -1;  // the wall whose line the path crossed
};

// DetectRoom: the path between two consecutive poses is tested against the current room's
// walls. Crossing a virtual wall pushes it outward and the robot stays; crossing a real wall
// leaves the room, into a known room whose polygon contains the pose (preferring the room on the
// far side of the same wall), else into a new room made with that wall. Crossing a real wall's
// line more than doorway_m beyond the part of it that was seen, where the camera saw through the
// line over more than open_span_m, is not leaving: the wall is set aside as a free wall, and the
// side becomes the nearest parallel free wall up to 3 m ahead of the robot, else a virtual wall
// just beyond it (not in the paper). With leave_when_outside (not in the paper), leaving across
// a real wall is ending a step beyond it, or more than outside_margin_m beyond it however the
// robot got there, and a step back in across it is not leaving.
// With enter_through_virtual_sides (not in the paper), crossing a virtual wall into a known
// room's outline enters that room instead of pushing the wall, and a push stops where a known
// room begins.
RoomChange DetectRoom(SlamMap* map, int current_room, const Pose2& previous, const Pose2& pose,
                      const RoomOptions& options);

// The camera at `eye` (world frame) saw free space up to each of `readings`: a virtual side of
// the room that at least 8 of the sight lines cross, within the side's stretch, is pushed out to
// where the nearest quarter of them ended beyond it, if that is 0.1 m or more (readings end at
// walls and furniture, seldom beyond: the room reaches at least that far), but not into a room
// already mapped beyond it. Returns whether a side moved. Not in the paper: a side the robot
// never faced kept its made-up distance however much of the room beyond it the camera saw.
bool PushVirtualSidesBySight(SlamMap* map, int room, const Eigen::Vector2d& eye,
                             const std::vector<Eigen::Vector2d>& readings);

// A virtual side of another room, lying beyond a real side of this room and within kParallelRad
// of parallel to it, that reaches past that side into this room (both ends of its stretch more
// than `margin` inside) across more than 0.3 m of the part of the side that was seen, takes the
// real side for its own: the two rooms share that wall. A side made up before this room was
// known (a bath's, 2 m from where the robot stood, reaching into the living room it entered
// later) no longer overlaps it. Returns the sides that took a wall. Not in the paper.
int ShareSidesReachedInto(SlamMap* map, int room, double margin);

// A virtual side both of whose neighbours are real walls that the camera saw through past their
// seen ends, towards the side, over more than `open_span` each: the room's walls end there, and
// beyond lies another room, seen through an opening as wide as the room (a corridor's end opening
// into a room; a door in an end wall whose stubs are too short to measure). The side turns real
// on the line through the farther of the two ends, if `robot` is inside it, so that crossing it
// leaves the room; it has no measurements until the room beyond measures it. Returns the side, or
// -1. Not in the paper.
int CloseOpenEnd(SlamMap* map, int room, const Eigen::Vector2d& robot, double open_span);

// Side k of the room has just turned real: a real side whose seen part lies wholly beyond it
// (both ends more than `outside_margin` outside the room) was never this room's (a wall seen
// through a doorway in side k, taken for a side while side k was still virtual). It becomes a
// free wall of the room, and the side a virtual wall along its line, to be pushed or measured
// again. Returns the walls that left their sides. Not in the paper.
std::vector<int> LeaveSidesOutside(SlamMap* map, int room, int k, double outside_margin);

// A real free wall of the room, `from` to `to` (its measured stretch when `just_confirmed`, else
// its seen part), within kParallelRad of parallel to a real side and its middle more than
// `outside_margin` outside it, takes that side when either
// - it was just confirmed, its stretch is at least SlamMap::kFaceM and the side was seen over
//   less (a side seen only as a face), or
// - it lies at most SlamMap::kBehindFaceM outside the side, its seen part between the side's
//   two neighbours and reaching more than SlamMap::kPastFaceEndM past the side's seen part (the
//   wall behind a face, seen past the face's end, whatever their lengths).
// The side's index, the first such. A cupboard's face taken for a side no longer hides the wall
// behind it. Not in the paper.
std::optional<int> FaceSideTakenBy(const SlamMap& map, const Room& room, const Wall& wall, const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to, double outside_margin, bool just_confirmed = true);

// After a rejected loop (not in the paper): what the room's keyframes since `entry_keyframe`
// measured of landmarks measured before it, the loop's evidence that did not fit, is forgotten.
void DropLoopEvidence(SlamMap* map, int room, int entry_keyframe);

// After a rejected loop (not in the paper): the robot was not in `room` since `entry_keyframe`.
// That visit's keyframes leave it for a new room of virtual walls around the robot, without
// what they measured of the room's older landmarks; the objects first seen since go with
// them. Returns the new room.
int SplitOffVisit(SlamMap* map, int room, int entry_keyframe, const Pose2& robot, const RoomOptions& options);

// Paper, Section III-H: two real, (near) parallel walls facing each other less than
// corridor_max_width apart. Returns the indices (in the room) of the pair.
std::optional<std::pair<int, int>> CorridorWalls(const SlamMap& map, const Room& room,
                                                 const LoopClosureOptions& options);

}  // namespace roomslam
