// AlignVirtualRoom (core/slam/rooms.h): a room of four virtual sides turns to the walls measured
// in it when none of them could take a side.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/slam/rooms.h"

namespace roomslam {
namespace {

constexpr double kGate = 25.0 * kDegree;  // the association's default angle gate

// A confirmed free wall of the room along the line from a to b.
int FreeWall(SlamMap* map, int room, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d n = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized();
  const int id = map->AddWall({n.dot(a), std::atan2(n.y(), n.x())}, true);
  map->walls[id].ExtendSeen(a, b);
  map->rooms[room].free_walls.push_back(id);
  return id;
}

void AddGraphPose(SlamMap* map, int room, const Pose2& pose) {
  Keyframe kf;
  kf.id = static_cast<int>(map->keyframes.size());
  kf.pose = pose;
  kf.room = room;
  map->keyframes.push_back(kf);
  map->rooms[room].keyframes.push_back(kf.id);
}

double OffAxes(double theta) { return std::fabs(std::remainder(theta, std::numbers::pi / 2)); }

TEST(AlignVirtualRoom, ARoomMadeAlongADiagonalHeadingTurnsToTheWallsSeenInIt) {
  SlamMap map;
  const Pose2 start(0.0, 0.0, std::numbers::pi / 4);  // the robot starts facing a diagonal
  const int room = CreateVirtualRoom(&map, start, RoomOptions{});
  AddGraphPose(&map, room, start);
  const Pose2 robot(3.0, 1.0, 0.0);
  AddGraphPose(&map, room, robot);
  // Nothing measured yet: nothing to turn to.
  EXPECT_FALSE(AlignVirtualRoom(&map, room, robot, kGate, RoomOptions{}));
  // The building runs along x and y, 45 degrees off every side.
  FreeWall(&map, room, {-2, -1.5}, {5, -1.5});
  FreeWall(&map, room, {5, -1.5}, {5, 3});
  ASSERT_TRUE(AlignVirtualRoom(&map, room, robot, kGate, RoomOptions{}));
  for (const int w : map.rooms[room].walls) {
    EXPECT_FALSE(map.walls[w].real);
    EXPECT_LT(OffAxes(map.walls[w].line.theta), 1e-9) << map.walls[w].line.theta;
  }
  // It holds both graph poses, 2 m (min_virtual_distance_m) in from its sides.
  for (const Eigen::Vector2d& p : {start.translation(), robot.translation()}) {
    EXPECT_TRUE(map.Contains(map.rooms[room], p));
    EXPECT_GE(map.InsideMargin(map.rooms[room], p), 2.0 - 1e-9);
  }
  // Turned once: now along the walls.
  EXPECT_FALSE(AlignVirtualRoom(&map, room, robot, kGate, RoomOptions{}));
}

TEST(AlignVirtualRoom, ARoomWithinTheGateOrWithARealSideStays) {
  SlamMap map;
  const Pose2 robot(0.0, 0.0, 0.3);  // 17 degrees off the walls: they can take its sides
  const int room = CreateVirtualRoom(&map, robot, RoomOptions{});
  AddGraphPose(&map, room, robot);
  FreeWall(&map, room, {-2, -1.5}, {5, -1.5});
  EXPECT_FALSE(AlignVirtualRoom(&map, room, robot, kGate, RoomOptions{}));
  // 45 degrees off, but one side is real: the room's directions were measured.
  SlamMap measured;
  const Pose2 diagonal(0.0, 0.0, std::numbers::pi / 4);
  const int other = CreateVirtualRoom(&measured, diagonal, RoomOptions{});
  AddGraphPose(&measured, other, diagonal);
  FreeWall(&measured, other, {-2, -1.5}, {5, -1.5});
  measured.walls[measured.rooms[other].walls[0]].real = true;
  EXPECT_FALSE(AlignVirtualRoom(&measured, other, diagonal, kGate, RoomOptions{}));
  // A free wall not yet confirmed is no evidence.
  SlamMap candidate;
  const int third = CreateVirtualRoom(&candidate, diagonal, RoomOptions{});
  AddGraphPose(&candidate, third, diagonal);
  candidate.walls[FreeWall(&candidate, third, {-2, -1.5}, {5, -1.5})].real = false;
  EXPECT_FALSE(AlignVirtualRoom(&candidate, third, diagonal, kGate, RoomOptions{}));
}

}  // namespace
}  // namespace roomslam
