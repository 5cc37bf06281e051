#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace roomslam {

// A stretch of a wall's line, from one end point to the other (world frame).
using WallPiece = std::array<Eigen::Vector2d, 2>;

// An immutable picture of the map after a step (paper, Section III-A), the only thing the
// renderer and the writers read. Walls are infinite lines x cos(theta) + y sin(theta) = rho in
// the world frame; a room's corner k is the intersection of its walls k and k+1 (mod 4), so wall
// k runs from corner k-1 to corner k.
struct WallSnapshot {
  int id = -1;
  double rho = 0.0, theta = 0.0;
  bool real = false;  // measured at least once; virtual walls were made up to close the room
  // Where its points were seen, in order along the line; the gaps between pieces are doorways
  // (or stretches never seen). Empty for virtual walls.
  std::vector<WallPiece> seen;
};

// A room, or one quadrilateral part of a room that is not a quadrilateral (an L-shaped room is
// two parts with the room's id, numbered by `part`); a part's side along a free wall's line
// (where the room was cut) is virtual in that part.
struct RoomSnapshot {
  int id = -1;
  int part = 0;
  bool corridor = false;
  std::array<WallSnapshot, 4> walls;
  std::array<Eigen::Vector2d, 4> polygon;
};

// A measured wall that none of a room's four sides took (a diagonal wall, a half wall), as the
// part of its line that was seen, from `from` to `to`.
struct FreeWallSnapshot {
  int id = -1;
  int room = -1;
  double rho = 0.0, theta = 0.0;
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
  std::vector<WallPiece> seen;  // as WallSnapshot::seen, within from-to
};

struct ObjectSnapshot {
  int id = -1;
  std::string class_name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int room = -1;
  int observations = 0;
};

// A loop closure, kept or rejected: what the new visit's measurements of the room's old
// landmarks add to the loop graph's optimal chi2, their scalar residuals, and the chi-square
// bound it was held to (CheckLoop).
struct LoopClosureSnapshot {
  int frame = 0;
  int from_room = -1, to_room = -1;
  double chi2 = 0.0;
  int dof = 0;
  double bound = 0.0;
};

struct MapSnapshot {
  std::vector<RoomSnapshot> rooms;
  std::vector<FreeWallSnapshot> free_walls;
  std::vector<ObjectSnapshot> objects;
  std::vector<LoopClosureSnapshot> loop_closures;
  std::vector<LoopClosureSnapshot> rejected_loops;
  int current_room = -1;
  // What produced the map, written into map.json so the file says what it holds.
  std::string method;
  // The run was interrupted: the map of the frames processed until then.
  bool partial = false;
  // What the map was made from, for `roomslam export` to find the frames again: the sequence
  // (absolute path) and what trajectory.txt beside map.json describes ("base" or "camera").
  // Empty where unknown.
  std::string source_sequence, source_trajectory_frame;
};

}  // namespace roomslam
