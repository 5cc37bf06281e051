#include "core/slam/rooms.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roomslam {
namespace {

TEST(CreateRoom, OneRealWallAndThreeVirtualOnesAroundTheRobot) {
  SlamMap map;
  RoomOptions options;  // min_virtual_distance 2 m
  const Pose2 robot(1.0, 1.0, 0.3);
  const int wall = map.AddWall(WallInWorldFrame({1.0, 0.0}, robot), true);  // 1 m ahead
  const Room& room = map.rooms[CreateRoom(&map, robot, wall, options)];
  EXPECT_EQ(room.walls[0], wall);
  for (int k = 1; k < 4; ++k) {
    const Wall& w = map.walls[room.walls[k]];
    EXPECT_FALSE(w.real);
    const WallLine seen = WallInRobotFrame(w.line, robot).Canonical();
    EXPECT_NEAR(seen.rho, 2.0, 1e-9);  // max(2, 1)
    EXPECT_NEAR(AngleDistance(seen.theta, k * M_PI / 2), 0.0, 1e-9);
  }
  EXPECT_TRUE(map.Contains(room, robot.translation()));
  EXPECT_NEAR(map.Area(room), 3.0 * 4.0, 1e-9);  // 1 + 2 ahead-behind, 2 + 2 across
  // Corner k is where walls k and k+1 meet.
  const auto corners = map.Corners(room);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(map.walls[room.walls[k]].line.SignedDistance(corners[k]), 0.0, 1e-9);
    EXPECT_NEAR(map.walls[room.walls[(k + 1) % 4]].line.SignedDistance(corners[k]), 0.0, 1e-9);
  }
}

TEST(CreateRoom, AFarWallKeepsItsDistance) {
  SlamMap map;
  const Pose2 robot;
  const int wall = map.AddWall({3.5, 0.0}, true);
  const Room& room = map.rooms[CreateRoom(&map, robot, wall, RoomOptions{})];
  EXPECT_NEAR(WallInRobotFrame(map.walls[room.walls[2]].line, robot).Canonical().rho, 3.5, 1e-9);
}

TEST(DetectRoom, CrossingAVirtualWallPushesItAndTheRobotStays) {
  SlamMap map;
  const int room = CreateVirtualRoom(&map, Pose2(), RoomOptions{});  // walls at 2 m
  const RoomChange change = DetectRoom(&map, room, Pose2(1.95, 0, 0), Pose2(2.05, 0, 0), RoomOptions{});
  EXPECT_EQ(change.kind, RoomChange::Kind::kPushedVirtualWall);
  EXPECT_EQ(change.room, room);
  EXPECT_TRUE(map.Contains(map.rooms[room], {2.05, 0}));
  EXPECT_NEAR(map.walls[change.crossed_wall].line.SignedDistance({2.05, 0}), -0.5, 1e-9);
}

TEST(DetectRoom, APoseCarriedPastAVirtualWallPushesItToo) {
  // An optimisation moved the previous frame's pose and the robot with it past the wall: the
  // step from the one to the other does not cross it, but the robot is outside the room.
  SlamMap map;
  const int room = CreateVirtualRoom(&map, Pose2(), RoomOptions{});  // walls at 2 m
  const RoomChange change = DetectRoom(&map, room, Pose2(2.05, 0, 0), Pose2(2.10, 0, 0), RoomOptions{});
  EXPECT_EQ(change.kind, RoomChange::Kind::kPushedVirtualWall);
  EXPECT_TRUE(map.Contains(map.rooms[room], {2.10, 0}));
  EXPECT_NEAR(map.walls[change.crossed_wall].line.SignedDistance({2.10, 0}), -0.5, 1e-9);
  // Inside, nothing moves.
  EXPECT_EQ(DetectRoom(&map, room, Pose2(0, 0, 0), Pose2(0.1, 0, 0), RoomOptions{}).kind, RoomChange::Kind::kStayed);
}

TEST(DetectRoom, CrossingARealWallCreatesARoomAndComingBackReentersTheFirst) {
  SlamMap map;
  RoomOptions options;
  const int wall = map.AddWall({1.0, 0.0}, true);  // x = 1, real
  const int first = CreateRoom(&map, Pose2(), wall, options);
  const RoomChange out = DetectRoom(&map, first, Pose2(0.95, 0, 0), Pose2(1.05, 0, 0), options);
  ASSERT_EQ(out.kind, RoomChange::Kind::kCreatedRoom);
  EXPECT_NE(out.room, first);
  EXPECT_EQ(map.rooms[out.room].walls[0], wall);  // the crossed wall is shared
  EXPECT_TRUE(map.Contains(map.rooms[out.room], {1.05, 0}));
  const RoomChange back = DetectRoom(&map, out.room, Pose2(1.05, 0, M_PI), Pose2(0.95, 0, M_PI), options);
  EXPECT_EQ(back.kind, RoomChange::Kind::kEnteredKnownRoom);
  EXPECT_EQ(back.room, first);
  // Moving inside a room changes nothing.
  EXPECT_EQ(DetectRoom(&map, first, Pose2(0, 0, 0), Pose2(0.1, 0, 0), options).kind, RoomChange::Kind::kStayed);
}

TEST(Corridor, TwoRealParallelWallsCloseTogether) {
  SlamMap map;
  const int a = map.AddWall({1.0, M_PI / 2}, true);   // y = 1
  const int b = map.AddWall({1.0, -M_PI / 2}, true);  // y = -1
  const int c = map.AddWall({5.0, 0.0}, false);
  const int d = map.AddWall({1.0, M_PI}, false);
  const int corridor = map.AddRoom({c, a, d, b});
  LoopClosureOptions options;
  const auto pair = CorridorWalls(map, map.rooms[corridor], options);
  ASSERT_TRUE(pair);
  EXPECT_EQ(map.rooms[corridor].walls[pair->first], a);
  EXPECT_EQ(map.rooms[corridor].walls[pair->second], b);
  options.corridor_max_width_m = 1.5;  // 2 m apart is no corridor then
  EXPECT_FALSE(CorridorWalls(map, map.rooms[corridor], options));
  map.walls[b].real = false;  // a virtual wall does not count
  EXPECT_FALSE(CorridorWalls(map, map.rooms[corridor], LoopClosureOptions{}));
}

TEST(MapSnapshot, LeavesOutObjectsSeenTooFewTimes) {
  SlamMap map;
  const Pose2 robot(1.0, 1.0, 0.0);
  const int wall = map.AddWall(WallInWorldFrame({1.0, 0.0}, robot), true);
  const int room = CreateRoom(&map, robot, wall, RoomOptions{});
  for (const int seen : {1, 2, 5}) {
    Object object;
    object.id = static_cast<int>(map.objects.size());
    object.class_name = "chair";
    object.room = room;
    object.observations = seen;
    map.objects.push_back(object);
  }
  EXPECT_EQ(map.Snapshot(room, "test").objects.size(), 3u);
  const MapSnapshot snapshot = map.Snapshot(room, "test", 2);
  ASSERT_EQ(snapshot.objects.size(), 2u);
  EXPECT_EQ(snapshot.objects[0].observations, 2);
  EXPECT_EQ(snapshot.objects[1].observations, 5);
}

}  // namespace
}  // namespace roomslam
