// DetectRoom's tests for leaving a room: across a real wall, where the robot ends, not only
// whether the step crossed the line; across a virtual wall, into a known room if there is one.

#include <gtest/gtest.h>

#include "core/slam/rooms.h"
#include "core/slam/slam_options.h"

namespace roomslam {
namespace {

// A room with a real wall at x = 1 (created from the origin) and its id.
int RoomWithRealWallAtOne(SlamMap* map, int* wall) {
  *wall = map->AddWall({1.0, 0.0}, true);
  return CreateRoom(map, Pose2(), *wall, RoomOptions{});
}

TEST(DetectRoom, BeyondARealWallByMoreThanTheMarginIsOutsideWithoutCrossingIt) {
  SlamMap map;
  int wall = -1;
  const int room = RoomWithRealWallAtOne(&map, &wall);
  RoomOptions options;
  // Entered past the wall within the margin (a known room's outline is met with that much slack):
  // still in the room while within it...
  const double inside_margin = 1.0 + 0.5 * options.outside_margin_m;
  EXPECT_EQ(DetectRoom(&map, room, Pose2(inside_margin, 0, 0), Pose2(inside_margin + 0.01, 0, 0), options).kind,
            RoomChange::Kind::kStayed);
  // ...and out once past it, though no step crossed the line.
  const double beyond = 1.0 + 2.0 * options.outside_margin_m;
  const RoomChange out = DetectRoom(&map, room, Pose2(beyond - 0.05, 0, 0), Pose2(beyond, 0, 0), options);
  ASSERT_EQ(out.kind, RoomChange::Kind::kCreatedRoom);
  EXPECT_EQ(out.crossed_wall, wall);
  EXPECT_TRUE(map.Contains(map.rooms[out.room], {beyond, 0}));
}

TEST(DetectRoom, AStepBackInAcrossARealWallIsNotLeaving) {
  SlamMap map;
  int wall = -1;
  const int room = RoomWithRealWallAtOne(&map, &wall);
  RoomOptions options;
  const RoomChange back = DetectRoom(&map, room, Pose2(1.1, 0, M_PI), Pose2(0.9, 0, M_PI), options);
  EXPECT_EQ(back.kind, RoomChange::Kind::kStayed);
  EXPECT_EQ(map.rooms.size(), 1u);

  // The paper's test, crossing in either direction, makes a room inside this one.
  options.leave_when_outside = false;
  const RoomChange crossed = DetectRoom(&map, room, Pose2(1.1, 0, M_PI), Pose2(0.9, 0, M_PI), options);
  EXPECT_EQ(crossed.kind, RoomChange::Kind::kCreatedRoom);
  EXPECT_EQ(map.rooms.size(), 2u);
}

TEST(DetectRoom, CrossingAVirtualSideIntoAKnownRoomEntersIt) {
  SlamMap map;
  RoomOptions options;
  const int known = CreateVirtualRoom(&map, Pose2(3.5, 0, 0), options);  // x from 1.5 to 5.5
  const int room = CreateVirtualRoom(&map, Pose2(), options);          // stops where `known` begins
  ASSERT_NEAR(map.walls[map.rooms[room].walls[0]].line.SignedDistance({1.5, 0}), 0.0, 1e-9);
  const RoomChange into = DetectRoom(&map, room, Pose2(1.45, 0, 0), Pose2(1.55, 0, 0), options);
  EXPECT_EQ(into.kind, RoomChange::Kind::kEnteredKnownRoom);
  EXPECT_EQ(into.room, known);
  EXPECT_FALSE(map.Contains(map.rooms[room], {1.55, 0}));  // the side stayed where it was

  // The paper pushes the side on, over the known room.
  options.enter_through_virtual_sides = false;
  const RoomChange pushed = DetectRoom(&map, room, Pose2(1.45, 0, 0), Pose2(1.55, 0, 0), options);
  EXPECT_EQ(pushed.kind, RoomChange::Kind::kPushedVirtualWall);
  EXPECT_TRUE(map.Contains(map.rooms[room], {1.55, 0}));
}

TEST(DetectRoom, ACrossedVirtualSideIsPushedNoFurtherThanAKnownRoomBeyondIt) {
  SlamMap map;
  RoomOptions options;
  CreateVirtualRoom(&map, Pose2(4.2, 0, 0), options);          // x from 2.2 to 6.2
  const int room = CreateVirtualRoom(&map, Pose2(), options);  // its side at x = 2
  const RoomChange pushed = DetectRoom(&map, room, Pose2(1.95, 0, 0), Pose2(2.05, 0, 0), options);
  ASSERT_EQ(pushed.kind, RoomChange::Kind::kPushedVirtualWall);
  EXPECT_NEAR(map.walls[pushed.crossed_wall].line.SignedDistance({2.2, 0}), 0.0, 1e-9);  // not 2.55
  EXPECT_TRUE(map.Contains(map.rooms[room], {2.05, 0}));
}

}  // namespace
}  // namespace roomslam
