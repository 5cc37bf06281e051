#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace roomslam {

// An immutable picture of the map after a step (paper, Section III-A), the only thing the
// renderer and the writers read. Walls are infinite lines x cos(theta) + y sin(theta) = rho in
// the world frame; a room's corner k is the intersection of its walls k and k+1 (mod 4), so wall
// k runs from corner k-1 to corner k.
struct WallSnapshot {
  int id = -1;
  double rho = 0.0, theta = 0.0;
  bool real = false;  // measured at least once; virtual walls were made up to close the room
};

struct RoomSnapshot {
  int id = -1;
  bool corridor = false;
  std::array<WallSnapshot, 4> walls;
  std::array<Eigen::Vector2d, 4> polygon;
};

struct ObjectSnapshot {
  int id = -1;
  std::string class_name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int room = -1;
  int observations = 0;
};

struct LoopClosureSnapshot {
  int frame = 0;
  int from_room = -1, to_room = -1;
};

struct MapSnapshot {
  std::vector<RoomSnapshot> rooms;
  std::vector<ObjectSnapshot> objects;
  std::vector<LoopClosureSnapshot> loop_closures;
  int current_room = -1;
  // What produced the map, written into map.json so the file says what it holds.
  std::string method;
};

}  // namespace roomslam
