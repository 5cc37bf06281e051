#include "core/sim/world_generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/random.h"

namespace roomslam {
namespace {

struct ObjectKind {
  const char* name;
  double width, depth, height;
};

constexpr ObjectKind kKinds[] = {
    {"chair", 0.5, 0.5, 0.9},        {"dining table", 1.2, 0.8, 0.75},
    {"sofa", 1.8, 0.8, 0.8},         {"refrigerator", 0.7, 0.7, 1.8},
    {"pottedplant", 0.5, 0.5, 1.1},  {"tvmonitor", 0.9, 0.25, 1.4},
    {"bench", 1.2, 0.4, 0.45},       {"sink", 0.8, 0.6, 0.9},
};

// Adds the wall from a to b, leaving the doorway [door_from, door_to] (distances along it).
void AddWall(World* world, Eigen::Vector2d a, Eigen::Vector2d b, double door_from = -1, double door_to = -1) {
  const double length = (b - a).norm();
  const Eigen::Vector2d u = (b - a) / length;
  if (door_from < 0) {
    world->walls.push_back({a, b, 2.5, false});
    return;
  }
  if (door_from > 1e-6) world->walls.push_back({a, a + door_from * u, 2.5, false});
  if (door_to < length - 1e-6) world->walls.push_back({a + door_to * u, b, 2.5, false});
}

// A room off the corridor: its extent along the corridor, its side, its doorway's centre.
struct PlacedRoom {
  double x0, x1;
  bool north;
  double door;
};

// Rooms alternate sides; each side is a row of rooms placed edge to edge. end_x: where the
// longer row ends.
std::vector<PlacedRoom> PlaceRooms(const GeneratedWorldOptions& o, Random* random, double* end_x) {
  std::vector<double> widths;
  for (int i = 0; i < o.rooms; ++i) widths.push_back(random->Uniform(o.min_room_width_m, o.max_room_width_m));
  double north_x = 0.0, south_x = 1.0;  // the sides start staggered
  std::vector<PlacedRoom> rooms;
  for (int i = 0; i < o.rooms; ++i) {
    const bool north = i % 2 == 0;
    double& x = north ? north_x : south_x;
    const double door = x + random->Uniform(1.2, widths[i] - 1.2);
    rooms.push_back({x, x + widths[i], north, door});
    x += widths[i];
  }
  *end_x = std::max(north_x, south_x);
  return rooms;
}

// Corridor side walls, with the doorways; closed ends, or ends with a doorway into the next
// corridor.
void AddCorridor(const std::vector<PlacedRoom>& rooms, double half, double length, World* world,
                 const std::string& name = "corridor", bool open_start = false, bool open_end = false) {
  for (const bool north : {true, false}) {
    const double y = north ? half : -half;
    double from = 0.0;
    for (const PlacedRoom& r : rooms) {
      if (r.north != north) continue;
      AddWall(world, {from, y}, {r.door - 0.5, y});
      from = r.door + 0.5;
    }
    AddWall(world, {from, y}, {length, y});
  }
  AddWall(world, {0.0, -half}, {0.0, half}, open_start ? half - 0.5 : -1, half + 0.5);
  AddWall(world, {length, -half}, {length, half}, open_end ? half - 0.5 : -1, half + 0.5);
  world->rooms.push_back({name, {{0, -half}, {length, -half}, {length, half}, {0, half}}});
}

// A room's far wall and side walls (shared walls are drawn once per room; two coincident
// segments render and raycast the same as one), and its objects along them, clear of the path
// in the middle.
void AddRoom(const PlacedRoom& r, int index, double half, const GeneratedWorldOptions& o, Random* random,
             World* world) {
  const double y0 = r.north ? half : -half;
  const double y1 = r.north ? half + o.room_depth_m : -half - o.room_depth_m;
  AddWall(world, {r.x0, y0}, {r.x0, y1});
  AddWall(world, {r.x1, y0}, {r.x1, y1});
  AddWall(world, {r.x0, y1}, {r.x1, y1});
  world->rooms.push_back({"room " + std::to_string(index),
                          {{r.x0, std::min(y0, y1)}, {r.x1, std::min(y0, y1)},
                           {r.x1, std::max(y0, y1)}, {r.x0, std::max(y0, y1)}}});
  const double sign = r.north ? 1.0 : -1.0;
  for (int k = 0; k < o.objects_per_room; ++k) {
    const ObjectKind& kind = kKinds[static_cast<std::size_t>(random->Uniform() * std::size(kKinds)) % std::size(kKinds)];
    Eigen::Vector2d position;
    double yaw = 0.0;
    switch (k % 3) {
      case 0:  // far wall
        position = {r.x0 + random->Uniform(1.0, r.x1 - r.x0 - 1.0), y1 - sign * (0.15 + kind.depth / 2)};
        break;
      case 1:  // left wall
        position = {r.x0 + 0.15 + kind.depth / 2, y0 + sign * random->Uniform(2.2, o.room_depth_m - 1.0)};
        yaw = M_PI / 2;
        break;
      default:  // right wall
        position = {r.x1 - 0.15 - kind.depth / 2, y0 + sign * random->Uniform(2.2, o.room_depth_m - 1.0)};
        yaw = M_PI / 2;
        break;
    }
    world->objects.push_back({kind.name, position, {kind.width, kind.depth, kind.height}, yaw});
  }
}

// The path: along the corridor's middle, into each room and around a triangle inside it.
std::vector<Eigen::Vector2d> CorridorPath(const std::vector<PlacedRoom>& rooms, double half,
                                          const GeneratedWorldOptions& o) {
  std::vector<Eigen::Vector2d> waypoints{{0.8, 0.0}};
  for (const PlacedRoom& r : rooms) {
    const double sign = r.north ? 1.0 : -1.0;
    const double y0 = sign * half;
    const double middle_x = 0.5 * (r.x0 + r.x1);
    waypoints.push_back({r.door, 0.0});
    waypoints.push_back({r.door, y0 + sign * 1.5});
    waypoints.push_back({middle_x + 0.8, y0 + sign * (o.room_depth_m - 2.0)});
    waypoints.push_back({middle_x - 0.8, y0 + sign * (o.room_depth_m - 2.2)});
    waypoints.push_back({r.door, y0 + sign * 1.2});
    waypoints.push_back({r.door, 0.0});
  }
  if (o.return_along_corridor) waypoints.push_back({1.5, 0.0});
  // Drop repeated waypoints (a door at the same x as the previous exit).
  std::vector<Eigen::Vector2d> path;
  for (const auto& p : waypoints) {
    if (path.empty() || (p - path.back()).norm() > 1e-3) path.push_back(p);
  }
  return path;
}

void RotateWorld(double angle_rad, World* world) {
  const Eigen::Rotation2Dd rotation(angle_rad);
  for (auto& w : world->walls) w.from = rotation * w.from, w.to = rotation * w.to;
  for (auto& obj : world->objects) obj.position = rotation * obj.position, obj.yaw += angle_rad;
  for (auto& room : world->rooms) {
    for (auto& p : room.polygon) p = rotation * p;
  }
  for (auto& p : world->path) p = rotation * p;
}

}  // namespace

World GenerateCorridorWorld(const GeneratedWorldOptions& o) {
  Random random(o.seed);
  World world;
  world.name = "corridor_" + std::to_string(o.rooms) + "_rooms";
  const double half = 0.5 * o.corridor_width_m;
  double end_x = 0.0;
  const std::vector<PlacedRoom> rooms = PlaceRooms(o, &random, &end_x);
  const double length = end_x + 1.0;
  AddCorridor(rooms, half, length, &world);
  for (std::size_t i = 0; i < rooms.size(); ++i) AddRoom(rooms[i], static_cast<int>(i), half, o, &random, &world);
  world.path = CorridorPath(rooms, half, o);
  if (o.rotation_rad != 0.0) RotateWorld(o.rotation_rad, &world);
  return world;
}

World GenerateFloorWorld(const GeneratedWorldOptions& o) {
  const int per_corridor = std::max(1, o.rooms_per_corridor);
  if (o.rooms <= per_corridor) return GenerateCorridorWorld(o);
  Random random(o.seed);
  World world;
  world.name = "floor_" + std::to_string(o.rooms) + "_rooms";
  const double half = 0.5 * o.corridor_width_m;
  const int corridors = (o.rooms + per_corridor - 1) / per_corridor;
  double x = 0.0;  // where this corridor starts
  double last_start = 0.0;
  for (int c = 0; c < corridors; ++c) {
    GeneratedWorldOptions block = o;
    block.rooms = std::min(per_corridor, o.rooms - c * per_corridor);
    block.return_along_corridor = false;
    double end_x = 0.0;
    const std::vector<PlacedRoom> rooms = PlaceRooms(block, &random, &end_x);
    const double length = end_x + 1.0;
    World part;
    AddCorridor(rooms, half, length, &part, "corridor " + std::to_string(c), c > 0, c + 1 < corridors);
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      AddRoom(rooms[i], c * per_corridor + static_cast<int>(i), half, block, &random, &part);
    }
    std::vector<Eigen::Vector2d> path = CorridorPath(rooms, half, block);
    if (c > 0) path.erase(path.begin());  // on from the last corridor's doorway, along the middle
    const Eigen::Vector2d shift(x, 0.0);
    for (auto& w : part.walls) w.from += shift, w.to += shift;
    for (auto& obj : part.objects) obj.position += shift;
    for (auto& room : part.rooms) {
      for (auto& p : room.polygon) p += shift;
    }
    for (auto& p : path) p += shift;
    world.walls.insert(world.walls.end(), part.walls.begin(), part.walls.end());
    world.objects.insert(world.objects.end(), part.objects.begin(), part.objects.end());
    world.rooms.insert(world.rooms.end(), part.rooms.begin(), part.rooms.end());
    world.path.insert(world.path.end(), path.begin(), path.end());
    last_start = x;
    x += length;
  }
  if (o.return_along_corridor) world.path.push_back({last_start + 1.5, 0.0});
  if (o.rotation_rad != 0.0) RotateWorld(o.rotation_rad, &world);
  return world;
}

}  // namespace roomslam
