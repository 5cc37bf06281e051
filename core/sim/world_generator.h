#pragma once

#include <cstdint>

#include "core/io/world.h"

namespace roomslam {

// Procedural floors for tests and scaling benchmarks: a straight corridor with rectangular rooms
// off both sides, each entered through a doorway, a few objects of several classes per room, and
// a path that visits every room in turn and then drives back along the corridor to the start
// (a corridor revisit).
struct GeneratedWorldOptions {
  int rooms = 4;
  std::uint64_t seed = 1;
  double corridor_width_m = 2.0;
  double room_depth_m = 5.0;
  double min_room_width_m = 4.0, max_room_width_m = 6.0;
  int objects_per_room = 3;
  double rotation_rad = 0.0;  // the whole floor turned about the start
  bool return_along_corridor = true;
  // GenerateFloorWorld: a corridor holds at most this many rooms. As many as the smallest floor
  // of `bench --rooms` by default, so that a large floor repeats what a small one is made of
  // and its cost per frame compares like with like.
  int rooms_per_corridor = 5;
};

World GenerateCorridorWorld(const GeneratedWorldOptions& options);

// A larger floor: corridors of at most rooms_per_corridor rooms each (as GenerateCorridorWorld
// makes them, the rooms off both sides), joined end to end through doorways in their end walls.
// The path visits every room of one corridor, goes on into the next, and at the end drives back
// along the last corridor (a corridor revisit). Up to rooms_per_corridor rooms it is
// GenerateCorridorWorld's floor.
World GenerateFloorWorld(const GeneratedWorldOptions& options);

}  // namespace roomslam
