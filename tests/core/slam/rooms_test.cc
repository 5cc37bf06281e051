#include "core/slam/rooms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/slam/room_graph.h"
#include "core/slam/slam_options.h"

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

TEST(CreateRoom, AMadeUpSideStopsWhereAKnownRoomBegins) {
  SlamMap map;
  // A known hall to the west: x from -4 to -0.5, y from -2 to 0.
  map.AddRoom({map.AddWall({-0.5, 0.0}, true), map.AddWall({0.0, M_PI / 2}, true), map.AddWall({4.0, M_PI}, true),
               map.AddWall({2.0, -M_PI / 2}, true)});
  // The robot has just crossed the wall y = 0 southwards, 0.9 m east of the hall's east wall.
  const Pose2 robot(0.4, -0.1, -M_PI / 2);
  const int crossed = map.AddWall({0.0, M_PI / 2}, true);
  const Room& room = map.rooms[CreateRoom(&map, robot, crossed, RoomOptions{})];
  double west = 0.0, east = 0.0, south = 0.0;
  for (int k = 1; k < 4; ++k) {
    const WallLine line = map.walls[room.walls[k]].line.Canonical();
    const Eigen::Vector2d normal = line.normal();
    if (normal.x() < -0.9) west = -line.rho;
    if (normal.x() > 0.9) east = line.rho;
    if (normal.y() < -0.9) south = -line.rho;
  }
  EXPECT_NEAR(west, -0.5, 1e-9);  // the hall's east wall, not 2 m from the robot
  EXPECT_NEAR(east, 2.4, 1e-9);   // nothing known there: 2 m
  EXPECT_NEAR(south, -2.1, 1e-9);
  // A room the robot stands in, or one off to the side of the new room's width, stops nothing.
  SlamMap open;
  open.AddRoom({open.AddWall({3.0, 0.0}, true), open.AddWall({3.0, M_PI / 2}, true), open.AddWall({3.0, M_PI}, true),
                open.AddWall({3.0, -M_PI / 2}, true)});  // around the robot
  // x from -8 to -1, y from -6 to -2.2: 1 m to the west, but beside the new room's 4 m width.
  open.AddRoom({open.AddWall({-1.0, 0.0}, true), open.AddWall({-2.2, M_PI / 2}, true),
                open.AddWall({8.0, M_PI}, true), open.AddWall({6.0, -M_PI / 2}, true)});
  const Room& around = open.rooms[CreateVirtualRoom(&open, Pose2(), RoomOptions{})];
  EXPECT_NEAR(open.Area(around), 16.0, 1e-9);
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

// Two rooms side by side, x 0-4 and 4-8, y 0-3: the first's south, west and shared east walls
// real, its north side virtual; the second's east and north sides virtual. The first room's
// graph poses moved 0.3 m along x and turned 0.05 rad about their centroid, the second's only
// moved by 0.2 m along y: each room's virtual walls move with its poses, the real ones stay.
TEST(CarryVirtualWalls, EachRoomsVirtualWallsFollowItsPoses) {
  SlamMap map;
  const int south = map.AddWall({0.0, -M_PI / 2}, true), west = map.AddWall({0.0, M_PI}, true);
  const int shared = map.AddWall({4.0, 0.0}, true), north = map.AddWall({3.0, M_PI / 2}, false);
  const int east = map.AddWall({8.0, 0.0}, false), north2 = map.AddWall({3.0, M_PI / 2}, false);
  const int first = map.AddRoom({south, shared, north, west});
  const int second = map.AddRoom({south, east, north2, shared});
  const Pose2 turn_about_centroid = Pose2(2.3, 1.5, 0.05) * Pose2(-2.0, -1.5, 0.0);
  std::vector<Pose2> before;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(3.0, 2.0, 0.5),
                                   Eigen::Vector3d(5.0, 1.0, 0.0), Eigen::Vector3d(7.0, 2.0, -0.5)}) {
    Keyframe kf;
    kf.id = static_cast<int>(map.keyframes.size());
    kf.room = kf.id < 2 ? first : second;
    before.emplace_back(p.x(), p.y(), p.z());
    kf.pose = kf.room == first ? turn_about_centroid * before.back()
                               : Pose2(0.0, 0.2, 0.0) * before.back();
    map.rooms[kf.room].keyframes.push_back(kf.id);
    map.keyframes.push_back(kf);
  }
  const WallLine shared_before = map.walls[shared].line;
  map.CarryVirtualWalls(before);
  // The first room's north side: the line y = 3 carried by the rigid motion of its poses.
  const WallLine expected = WallInWorldFrame(WallLine{3.0, M_PI / 2}, turn_about_centroid);
  EXPECT_NEAR(map.walls[north].line.rho, expected.rho, 1e-9);
  EXPECT_NEAR(map.walls[north].line.theta, expected.theta, 1e-9);
  EXPECT_NEAR(map.walls[north].line.theta, M_PI / 2 + 0.05, 1e-9);
  // The second room's sides moved 0.2 m north: its north side, not its east one.
  EXPECT_NEAR(map.walls[north2].line.rho, 3.2, 1e-9);
  EXPECT_NEAR(map.walls[east].line.rho, 8.0, 1e-9);
  EXPECT_NEAR(map.walls[east].line.theta, 0.0, 1e-9);
  EXPECT_EQ(map.walls[shared].line.rho, shared_before.rho);
  EXPECT_EQ(map.walls[south].line.theta, -M_PI / 2);
}

TEST(Wall, SeenPartGrowsAlongTheLine) {
  Wall wall;
  wall.line = {2.0, 0.0};  // x = 2
  EXPECT_EQ(wall.BeyondSeen({2.0, 10.0}), 0.0);  // nothing seen: no bound
  wall.ExtendSeen({2.1, 1.0}, {1.9, 3.0});      // feet on the line: (2, 1) to (2, 3)
  EXPECT_NEAR(wall.SeenLength(), 2.0, 1e-9);
  wall.ExtendSeen({2.0, 2.5}, {2.0, -1.0});
  EXPECT_NEAR(wall.SeenLength(), 4.0, 1e-9);
  EXPECT_NEAR(wall.BeyondSeen({0.0, 2.0}), 0.0, 1e-9);
  EXPECT_NEAR(wall.BeyondSeen({2.0, 4.5}), 1.5, 1e-9);
  EXPECT_NEAR(wall.BeyondSeen({5.0, -1.5}), 0.5, 1e-9);
}

// A seen real wall along the line from a to b.
int SeenWall(SlamMap* map, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d n = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized();
  const int id = map->AddWall({n.dot(a), std::atan2(n.y(), n.x())}, true);
  map->walls[id].ExtendSeen(a, b);
  return id;
}

TEST(DominantDirection, IsTheLengthWeightedDirectionModuloNinetyDegrees) {
  SlamMap map;
  EXPECT_FALSE(map.DominantDirection());
  const double turn = 0.3;
  const Eigen::Vector2d along(std::cos(turn), std::sin(turn)), across(-std::sin(turn), std::cos(turn));
  SeenWall(&map, {0, 0}, 5.0 * along);
  SeenWall(&map, {0, 0}, 3.0 * across);
  SeenWall(&map, {1, 1}, Eigen::Vector2d(1, 1) + 1.5 * Eigen::Vector2d(1, 1).normalized());  // diagonal
  const auto dominant = map.DominantDirection();
  ASSERT_TRUE(dominant);
  // Walls at 0.3 and 0.3 + 90 degrees outweigh the one at 45 degrees (mod 90, 45 is 0.785 - 0.3 off).
  EXPECT_LT(std::fabs(*dominant - turn), 0.15);
}

TEST(CreateRoom, ADiagonalWallDoesNotTurnTheRoom) {
  SlamMap map;
  SeenWall(&map, {-5, -2}, {5, -2});  // the building runs along x and y
  SeenWall(&map, {-5, -2}, {-5, 3});
  const Pose2 robot(0.0, 0.0, 0.2);
  // Crossed into the new room: a wall at 45 degrees, 0.3 m behind the robot.
  const Eigen::Vector2d n = Eigen::Vector2d(-1, -1).normalized();
  const int diagonal = map.AddWall({0.3, std::atan2(n.y(), n.x())}, true);
  const Room& room = map.rooms[CreateRoom(&map, robot, diagonal, RoomOptions{})];
  ASSERT_EQ(room.free_walls.size(), 1u);
  EXPECT_EQ(room.free_walls[0], diagonal);
  for (const int w : room.walls) {
    EXPECT_FALSE(map.walls[w].real);
    const double theta = map.walls[w].line.theta;
    EXPECT_LT(std::fabs(std::remainder(theta, M_PI / 2)), 1e-9) << theta;  // along the axes
  }
  // The side towards the diagonal wall stands where the wall's foot is.
  EXPECT_NEAR(map.InsideMargin(room, robot.translation()), 0.3, 1e-9);
  EXPECT_TRUE(map.Contains(room, robot.translation()));
}

TEST(DetectRoom, WalkingPastTheEndOfASeenWallSetsItAside) {
  SlamMap map;
  const Pose2 robot;
  // A real wall 1 m ahead, seen only from y = -0.5 to 0.5 (a half wall, a cupboard's face).
  const int wall = SeenWall(&map, {1.0, -0.5}, {1.0, 0.5});
  const int room = CreateRoom(&map, robot, wall, RoomOptions{});
  RoomOptions options;  // doorway_m 1, open_span_m 2
  // Not seen through yet: the line past the seen part may be wall the camera did not see.
  SlamMap unseen = map;
  EXPECT_EQ(DetectRoom(&unseen, room, Pose2(0.95, 2.0, 0), Pose2(1.05, 2.0, 0), options).kind,
            RoomChange::Kind::kCreatedRoom);
  // The camera at the origin saw the floor beyond the line from y = 0.6 to 3.
  for (double y = 0.6; y <= 3.0; y += 0.05) {
    for (int twice = 0; twice < 2; ++twice) map.walls[wall].NoteSightLine({0.0, 0.0}, {2.0, 2.0 * y});
  }
  // Crossing its line 0.8 m past the seen part is a doorway at its end: the robot leaves.
  SlamMap copy = map;
  EXPECT_EQ(DetectRoom(&copy, room, Pose2(0.95, 1.3, 0), Pose2(1.05, 1.3, 0), options).kind,
            RoomChange::Kind::kCreatedRoom);
  // 1.5 m past it, where the camera saw through the line: not the room's boundary, set aside,
  // the side turns virtual.
  const RoomChange change = DetectRoom(&map, room, Pose2(0.95, 2.0, 0), Pose2(1.05, 2.0, 0), options);
  EXPECT_EQ(change.kind, RoomChange::Kind::kSetAsideWall);
  EXPECT_EQ(change.room, room);
  const Room& r = map.rooms[room];
  EXPECT_EQ(r.free_walls, std::vector<int>{wall});
  EXPECT_FALSE(map.walls[r.walls[0]].real);
  EXPECT_NEAR(map.InwardDistance(r, 0, {1.05, 2.0}), options.virtual_push_m, 1e-9);
}

TEST(DetectRoom, AWallAnotherRoomHasForASideIsLeftThroughHoweverOpen) {
  SlamMap map;
  // The side 1 m ahead, seen only from y = -0.5 to 0.5, the camera seeing through its line from
  // y = 0.6 to 3, as above: crossed at y = 2, it would be set aside.
  const int wall = SeenWall(&map, {1.0, -0.5}, {1.0, 0.5});
  const int room = CreateRoom(&map, Pose2(), wall, RoomOptions{});
  for (double y = 0.6; y <= 3.0; y += 0.05) {
    for (int twice = 0; twice < 2; ++twice) map.walls[wall].NoteSightLine({0.0, 0.0}, {2.0, 2.0 * y});
  }
  // But another room beyond it has it for a side (a corridor the room opens into over its
  // width): the line is the boundary between the two, and the robot crossing it enters that room.
  const int beyond = CreateRoom(&map, Pose2(2.0, 2.0, 0.0), wall, RoomOptions{});
  ASSERT_TRUE(map.Contains(map.rooms[beyond], {1.05, 2.0}));
  const RoomChange change = DetectRoom(&map, room, Pose2(0.95, 2.0, 0), Pose2(1.05, 2.0, 0), RoomOptions{});
  EXPECT_EQ(change.kind, RoomChange::Kind::kEnteredKnownRoom);
  EXPECT_EQ(change.room, beyond);
  EXPECT_EQ(map.rooms[room].walls[0], wall);
}

TEST(DetectRoom, ASetAsideSideBecomesTheFreeWallAheadOfTheRobot) {
  SlamMap map;
  const Pose2 robot;
  // A cupboard's face 1 m ahead taken for the side; the wall 0.4 m behind it kept as a free wall.
  const int face = SeenWall(&map, {1.0, -0.5}, {1.0, 0.5});
  const int room_id = CreateRoom(&map, robot, face, RoomOptions{});
  const int behind = SeenWall(&map, {1.4, -1.0}, {1.4, 3.0});
  const int far = SeenWall(&map, {5.0, -1.0}, {5.0, 3.0});  // more than 3 m ahead: not taken
  map.rooms[room_id].free_walls = {far, behind};
  for (double y = 0.6; y <= 3.0; y += 0.05) {
    for (int twice = 0; twice < 2; ++twice) map.walls[face].NoteSightLine({0.0, 0.0}, {1.3, 1.3 * y});
  }
  const RoomChange change = DetectRoom(&map, room_id, Pose2(0.95, 2.0, 0), Pose2(1.05, 2.0, 0), RoomOptions{});
  EXPECT_EQ(change.kind, RoomChange::Kind::kSetAsideWall);
  const Room& room = map.rooms[room_id];
  EXPECT_EQ(room.walls[0], behind);
  EXPECT_EQ(room.free_walls, (std::vector<int>{far, face}));
}

// A corridor along x, its walls y = -0.6 and 0.6 seen from x = 0 to 10, its east end still
// virtual at x = 12; beyond x = 10 lies a room wider than it, seen through the end's doorway.
TEST(CloseOpenEnd, ACorridorWhoseWallsAreSeenThroughPastTheirEndsEndsWhereTheyDo) {
  auto corridor = [](SlamMap* map) {
    const int south = SeenWall(map, {0.0, -0.6}, {10.0, -0.6});
    const int north = SeenWall(map, {0.0, 0.6}, {10.0, 0.6});
    return map->AddRoom({map->AddWall({12.0, 0.0}, false), north, map->AddWall({2.0, M_PI}, false), south});
  };
  // Sight lines from (9.5, 0) to readings 3 m out to either side, crossing both walls' lines
  // from 0.2 to 2.8 m past their ends.
  auto see_past_the_ends = [](SlamMap* map, int room, bool both) {
    for (double crossing = 10.2; crossing <= 12.8; crossing += 0.05) {
      const double reading_x = 9.5 + (crossing - 9.5) * 3.0 / 0.6;
      for (int twice = 0; twice < 2; ++twice) {
        map->walls[map->rooms[room].walls[1]].NoteSightLine({9.5, 0.0}, {reading_x, 3.0});
        if (both) map->walls[map->rooms[room].walls[3]].NoteSightLine({9.5, 0.0}, {reading_x, -3.0});
      }
    }
  };
  RoomOptions options;  // open_span_m 2
  SlamMap map;
  const int room = corridor(&map);
  EXPECT_EQ(CloseOpenEnd(&map, room, {9.5, 0.0}, options.open_span_m), -1) << "not seen through";
  see_past_the_ends(&map, room, /*both=*/false);
  EXPECT_EQ(CloseOpenEnd(&map, room, {9.5, 0.0}, options.open_span_m), -1) << "one wall ends, the other may not";
  see_past_the_ends(&map, room, /*both=*/true);
  SlamMap late = map;
  EXPECT_EQ(CloseOpenEnd(&late, room, {10.3, 0.0}, options.open_span_m), -1) << "the robot already past the ends";
  ASSERT_EQ(CloseOpenEnd(&map, room, {9.5, 0.0}, options.open_span_m), 0);
  const Wall& end = map.walls[map.rooms[room].walls[0]];
  EXPECT_TRUE(end.real);
  EXPECT_NEAR(end.line.SignedDistance({10.0, 0.0}), 0.0, 1e-9);
  EXPECT_NEAR(AngleDistance(end.line.theta, 0.0), 0.0, 1e-9);
  // Walking through the opening leaves the corridor for a new room beyond it.
  const RoomChange change = DetectRoom(&map, room, Pose2(9.95, 0, 0), Pose2(10.05, 0, 0), options);
  EXPECT_EQ(change.kind, RoomChange::Kind::kCreatedRoom);
  EXPECT_EQ(map.rooms[change.room].walls[0], map.rooms[room].walls[0]);
}

TEST(SlamMap, AWallSeenPastTheEndOfAFaceIsInsideTheRoom) {
  SlamMap map;
  // A side 1 m ahead seen only from y = -0.5 to 0.5 (a cupboard's face taken for it).
  const int face = SeenWall(&map, {1.0, -0.5}, {1.0, 0.5});
  const Room& room = map.rooms[CreateRoom(&map, Pose2(), face, RoomOptions{})];
  const Eigen::Vector2d eye(0.0, 0.0), past_the_end(1.5, 3.0), behind_the_face(1.5, 0.3);
  EXPECT_FALSE(map.InsideRealWalls(room, past_the_end, 0.3));
  EXPECT_FALSE(map.InsideRealWalls(room, behind_the_face, 0.3));
  // The sight line to the first crosses the face's line at y = 2, 1.5 m past its seen end: the
  // camera saw past the face (seen over less than kFaceM). The second lies behind the face.
  EXPECT_TRUE(map.SeenInsideRealWalls(room, eye, past_the_end, 0.3, 1.0));
  EXPECT_FALSE(map.SeenInsideRealWalls(room, eye, behind_the_face, 0.3, 1.0));
  EXPECT_FALSE(map.SeenInsideRealWalls(room, eye, past_the_end, 0.3, 2.0));  // within 2 m of it
  EXPECT_TRUE(map.SeenInsideRealWalls(room, eye, {0.8, 3.0}, 0.3, 1.0));     // on the inner side
  // A side seen over kFaceM or more is a wall, not a face: what lies beyond it is another room's.
  map.walls[face].ExtendSeen({1.0, -1.5}, {1.0, 0.5});
  EXPECT_FALSE(map.SeenInsideRealWalls(room, eye, past_the_end, 0.3, 1.0));
}

TEST(PushVirtualSidesBySight, AVirtualSideMovesToWhereTheNearestQuarterOfTheSightLinesEnded) {
  // A room 3 m across (y = -1.5 to 1.5, real), its east and west sides virtual at x = 2 and -2.
  const auto make = [](SlamMap* map) {
    return map->AddRoom({map->AddWall({2.0, 0.0}, false), map->AddWall({1.5, M_PI / 2}, true),
                         map->AddWall({2.0, M_PI}, false), map->AddWall({1.5, -M_PI / 2}, true)});
  };
  const Eigen::Vector2d eye(0.0, 0.0);
  // Twenty readings of a wall at x = 4 and four through a doorway in it, at x = 8.
  std::vector<Eigen::Vector2d> readings;
  for (int i = 0; i < 20; ++i) readings.emplace_back(4.0, -1.0 + 0.1 * i);
  for (int i = 0; i < 4; ++i) readings.emplace_back(8.0, 0.1 * i);
  SlamMap map;
  const int room = make(&map);
  EXPECT_TRUE(PushVirtualSidesBySight(&map, room, eye, readings));
  const auto east = [&](const SlamMap& m, int r) { return m.walls[m.rooms[r].walls[0]].line.Canonical().rho; };
  EXPECT_NEAR(east(map, room), 4.0, 1e-9);
  EXPECT_NEAR(map.walls[map.rooms[room].walls[2]].line.Canonical().rho, 2.0, 1e-9);  // nothing seen west
  // Seven sight lines are not enough; nor are readings whose sight lines cross the side's line
  // beyond the room's corners (at y = 1.5 and more).
  SlamMap few;
  const int few_room = make(&few);
  EXPECT_FALSE(PushVirtualSidesBySight(&few, few_room, eye, {readings.begin(), readings.begin() + 7}));
  std::vector<Eigen::Vector2d> past_the_corner;
  for (int i = 0; i < 20; ++i) past_the_corner.emplace_back(4.0, 3.2 + 0.1 * i);
  EXPECT_FALSE(PushVirtualSidesBySight(&few, few_room, eye, past_the_corner));
  EXPECT_NEAR(east(few, few_room), 2.0, 1e-9);
  // A room already mapped from x = 3 on, across the side's stretch, stops the push there.
  SlamMap next;
  next.AddRoom({next.AddWall({6.0, 0.0}, true), next.AddWall({1.5, M_PI / 2}, true), next.AddWall({-3.0, M_PI}, true),
                next.AddWall({1.5, -M_PI / 2}, true)});
  const int pushed = make(&next);
  EXPECT_TRUE(PushVirtualSidesBySight(&next, pushed, eye, readings));
  EXPECT_NEAR(east(next, pushed), 3.0, 1e-9);
}

TEST(ShareSidesReachedInto, AMadeUpSideReachingIntoARoomTakesThatRoomsWall) {
  // A living room x 2 to 7, y 0 to 6, its west wall seen from y = 0 to 6; a bath west of it,
  // x 0 to 2, y 4 to 6.5, made first, its east side made up at x = 3 (1 m into the living room).
  const auto make = [](SlamMap* map, double seen_to, double bath_east) {
    const int west = SeenWall(map, {2.0, 0.0}, {2.0, seen_to});
    map->AddRoom({map->AddWall({bath_east, 0.0}, false), SeenWall(map, {2.0, 6.5}, {0.0, 6.5}),
                  SeenWall(map, {0.0, 6.5}, {0.0, 4.0}), SeenWall(map, {0.0, 4.0}, {2.0, 4.0})});
    return map->AddRoom({SeenWall(map, {7.0, 0.0}, {7.0, 6.0}), SeenWall(map, {7.0, 6.0}, {2.0, 6.0}), west,
                         SeenWall(map, {2.0, 0.0}, {7.0, 0.0})});
  };
  SlamMap map;
  const int living = make(&map, 6.0, 3.0);
  EXPECT_EQ(ShareSidesReachedInto(&map, living, 0.3), 1);
  EXPECT_EQ(map.rooms[0].walls[0], map.rooms[living].walls[2]);  // the bath's east side is the wall
  EXPECT_EQ(ShareSidesReachedInto(&map, living, 0.3), 0);        // once
  // Not where the living room's wall was seen only south of the bath (y = 0 to 3.5), nor where
  // the made-up side reaches in by less than the margin.
  SlamMap unseen;
  const int unseen_living = make(&unseen, 3.5, 3.0);
  EXPECT_EQ(ShareSidesReachedInto(&unseen, unseen_living, 0.3), 0);
  SlamMap shallow;
  const int shallow_living = make(&shallow, 6.0, 2.2);
  EXPECT_EQ(ShareSidesReachedInto(&shallow, shallow_living, 0.3), 0);
  EXPECT_FALSE(shallow.walls[shallow.rooms[0].walls[0]].real);
}

TEST(LeaveSidesOutside, AWallSeenThroughADoorwayLeavesTheSideItTookOnceTheDoorwaysWallIsReal) {
  SlamMap map;
  // A corridor along x, its north wall y = 0.65 real, its south and west sides still virtual.
  const int north = SeenWall(&map, {0.0, 0.65}, {3.0, 0.65});
  const int west = map.AddWall({2.0, M_PI}, false);
  const int south = map.AddWall({2.0, -M_PI / 2}, false);
  // Its east side x = 3.9 was taken from a wall seen through a doorway in the south wall, south
  // of the corridor (y from -1.9 to -1.1).
  const int beyond = SeenWall(&map, {3.9, -1.9}, {3.9, -1.1});
  const int room_id = map.AddRoom({beyond, north, west, south});
  // The south side turns real at y = -0.65: the east side's seen part lies wholly outside.
  map.walls[south].line = {0.65, -M_PI / 2};
  map.walls[south].real = true;
  EXPECT_EQ(LeaveSidesOutside(&map, room_id, 3, 0.3), std::vector<int>{beyond});
  const Room& room = map.rooms[room_id];
  EXPECT_NE(room.walls[0], beyond);
  EXPECT_FALSE(map.walls[room.walls[0]].real);
  EXPECT_NEAR(map.walls[room.walls[0]].line.Canonical().rho, 3.9, 1e-9);  // a virtual wall along its line
  EXPECT_NE(std::find(room.free_walls.begin(), room.free_walls.end(), beyond), room.free_walls.end());
  EXPECT_TRUE(map.walls[beyond].real);  // kept in the map, as a free wall
  // A side seen partly inside the room stays.
  SlamMap other;
  const int n = SeenWall(&other, {0.0, 0.65}, {3.0, 0.65});
  const int e = SeenWall(&other, {3.9, -1.9}, {3.9, -0.5});
  const int s = SeenWall(&other, {0.0, -0.65}, {3.0, -0.65});
  const int r = other.AddRoom({e, n, other.AddWall({2.0, M_PI}, false), s});
  EXPECT_TRUE(LeaveSidesOutside(&other, r, 3, 0.3).empty());
  EXPECT_EQ(other.rooms[r].walls[0], e);
}

TEST(FaceSideTakenBy, ALongWallBeyondAFaceTakesItsSide) {
  SlamMap map;
  // The room's side 1 m ahead seen only from y = -0.5 to 0.5 (a cupboard's face taken for it).
  const int face = SeenWall(&map, {1.0, -0.5}, {1.0, 0.5});
  const int room_id = CreateRoom(&map, Pose2(), face, RoomOptions{});
  const int side = static_cast<int>(std::find(map.rooms[room_id].walls.begin(), map.rooms[room_id].walls.end(), face) -
                                    map.rooms[room_id].walls.begin());
  ASSERT_LT(side, 4);
  // A free wall 1.5 m behind the face, confirmed along 2 m of it.
  const int behind = map.AddWall({2.5, 0.0}, true);
  const Room& room = map.rooms[room_id];
  EXPECT_EQ(FaceSideTakenBy(map, room, map.walls[behind], {2.5, -1.0}, {2.5, 1.0}, 0.3), side);
  // Seen over less than kFaceM, it might be a face itself: it takes nothing.
  EXPECT_FALSE(FaceSideTakenBy(map, room, map.walls[behind], {2.5, -0.5}, {2.5, 0.5}, 0.3));
  // Nor does a wall turned 20 degrees, or one that is not beyond the side (by the margin).
  const int turned = map.AddWall({2.5, 20.0 * kDegree}, true);
  EXPECT_FALSE(FaceSideTakenBy(map, room, map.walls[turned], {2.5, -1.0}, {2.5, 1.0}, 0.3));
  const int just_behind = map.AddWall({1.2, 0.0}, true);
  EXPECT_FALSE(FaceSideTakenBy(map, room, map.walls[just_behind], {1.2, -1.0}, {1.2, 1.0}, 0.3));
  // Once the side has been seen over kFaceM or more it is a wall, not a face.
  map.walls[face].ExtendSeen({1.0, -1.5}, {1.0, 0.5});
  EXPECT_FALSE(FaceSideTakenBy(map, room, map.walls[behind], {2.5, -1.0}, {2.5, 1.0}, 0.3));
}

// A wardrobe's face taken for the side 1 m ahead, seen over 2 m (a wall, by its length), with
// the wall 0.5 m behind it seen past the face's end.
TEST(FaceSideTakenBy, AWallCloseBehindAFaceSeenPastItsEndTakesTheSideWhateverTheLengths) {
  SlamMap map;
  const int face = SeenWall(&map, {1.0, -1.5}, {1.0, 0.5});
  const int room_id = CreateRoom(&map, Pose2(), face, RoomOptions{});
  const Room& room = map.rooms[room_id];
  const int side = static_cast<int>(std::find(room.walls.begin(), room.walls.end(), face) - room.walls.begin());
  ASSERT_LT(side, 4);
  const auto taken = [&](int wall) {
    return FaceSideTakenBy(map, room, map.walls[wall], map.walls[wall].seen_from, map.walls[wall].seen_to, 0.3,
                           /*just_confirmed=*/false);
  };
  const int behind = SeenWall(&map, {1.5, 0.8}, {1.5, 1.6});  // 0.8 m of it, past the face's end
  EXPECT_EQ(taken(behind), side);
  // Not when it lies farther behind than kBehindFaceM, is seen only alongside the face, or lies
  // beyond a neighbouring side (the next room's wall, seen round a corner).
  EXPECT_FALSE(taken(SeenWall(&map, {2.5, 0.8}, {2.5, 1.6})));
  EXPECT_FALSE(taken(SeenWall(&map, {1.5, -1.0}, {1.5, 0.0})));
  EXPECT_FALSE(taken(SeenWall(&map, {1.5, 2.5}, {1.5, 3.5})));

  // Seen from the robot, a point on it lies behind the face; one behind the seen face does not.
  const Eigen::Vector2d eye(0.0, 0.0);
  EXPECT_TRUE(map.BehindFace(room, eye, {1.5, 1.4}, 0.3));    // the sight line passes 0.43 m past the end
  EXPECT_FALSE(map.BehindFace(room, eye, {1.5, 0.0}, 0.3));   // through the face
  EXPECT_FALSE(map.BehindFace(room, eye, {1.5, 0.9}, 0.3));   // 0.1 m past: within kPastFaceEndM
  EXPECT_FALSE(map.BehindFace(room, eye, {2.5, 2.0}, 0.3));   // 1.5 m behind
}

TEST(Wall, CountsWhereTheCameraSawThroughIt) {
  SlamMap map;
  Wall& wall = map.walls[SeenWall(&map, {0.0, 0.0}, {10.0, 0.0})];  // the line y = 0
  const Eigen::Vector2d camera(0.0, -2.0);
  // A doorway from x = 4 to 5: readings beyond the line through it, twice each.
  for (double x = 4.05; x < 5.0; x += 0.05) {
    for (int twice = 0; twice < 2; ++twice) wall.NoteSightLine(camera, {x * 1.5, 1.0});
  }
  EXPECT_GT(wall.OpenSpan({4.5, 0.0}), 0.7);
  EXPECT_LT(wall.OpenSpan({4.5, 0.0}), 1.3);
  EXPECT_EQ(wall.OpenSpan({2.0, 0.0}), 0.0);
  // Readings on the wall itself, or short of it, do not count; a reading seen once is noise.
  const auto bins = wall.open_bins;
  wall.NoteSightLine(camera, {2.0, 0.1});
  wall.NoteSightLine(camera, {2.0, -0.5});
  EXPECT_EQ(wall.open_bins, bins);
  wall.NoteSightLine(camera, {3.0, 2.0});
  EXPECT_EQ(wall.OpenSpan({1.5, 0.0}), 0.0);
  // Past the wall's end, from x = 10 to 14: one open stretch, a bin without readings bridged.
  for (double x = 10.0; x < 14.0; x += 0.1) {
    if (x > 12.0 && x < 12.2) continue;
    for (int twice = 0; twice < 2; ++twice) wall.NoteSightLine(camera, {x * 1.5, 1.0});
  }
  EXPECT_NEAR(wall.OpenSpan({11.0, 0.0}), 4.0, 0.25);
}

TEST(Wall, SeenOverlapIsTheSharedStretchAlongTheLine) {
  SlamMap map;
  const Wall& wall = map.walls[SeenWall(&map, {0.0, 0.0}, {4.0, 0.0})];
  EXPECT_NEAR(wall.SeenOverlap({3.0, 0.3}, {6.0, 0.3}), 1.0, 1e-9);
  EXPECT_NEAR(wall.SeenOverlap({6.0, 0.0}, {-1.0, 0.0}), 4.0, 1e-9);
  EXPECT_EQ(wall.SeenOverlap({5.0, 0.0}, {6.0, 0.0}), 0.0);
}

TEST(Wall, CoveredPiecesLeaveTheDoorwayOpen) {
  SlamMap map;
  Wall& wall = map.walls[SeenWall(&map, {0.0, 0.0}, {6.0, 0.0})];
  // Two graph poses see the wall from x = 0 to 2.5 and from 3.5 to 6 (a 1 m doorway between);
  // a third sees 4 to 5 only; one stray pose covers the doorway.
  for (int pose = 0; pose < 2; ++pose) {
    wall.NoteCovered({0.0, 0.1}, {2.5, 0.1});
    wall.NoteCovered({3.5, -0.1}, {6.0, -0.1});
  }
  wall.NoteCovered({4.0, 0.0}, {5.0, 0.0});
  wall.NoteCovered({2.4, 0.0}, {3.6, 0.0});
  const auto pieces = wall.CoveredPieces(2);
  ASSERT_EQ(pieces.size(), 2u);
  std::vector<std::pair<double, double>> spans;  // in x, whichever way the line runs
  for (const auto& piece : pieces) {
    spans.emplace_back(std::min(piece[0].x(), piece[1].x()), std::max(piece[0].x(), piece[1].x()));
    EXPECT_NEAR(piece[0].y(), 0.0, 1e-9) << "on the line";
    EXPECT_NEAR(piece[1].y(), 0.0, 1e-9);
  }
  std::sort(spans.begin(), spans.end());
  EXPECT_NEAR(spans[0].first, 0.0, 0.2);
  EXPECT_NEAR(spans[0].second, 2.5, 0.2);
  EXPECT_NEAR(spans[1].first, 3.5, 0.2);
  EXPECT_NEAR(spans[1].second, 6.0, 0.2);
  // Seen once is enough when asked: the stray pose closes the doorway.
  EXPECT_EQ(wall.CoveredPieces(1).size(), 1u);
  // A gap of one bin (0.2 m) is bridged.
  Wall& other = map.walls[SeenWall(&map, {0.0, 2.0}, {4.0, 2.0})];
  other.NoteCovered({0.0, 2.0}, {1.9, 2.0});
  other.NoteCovered({2.1, 2.0}, {4.0, 2.0});
  EXPECT_EQ(other.CoveredPieces(1).size(), 1u);
}

TEST(Wall, AbsorbTakesTheOtherWallsBinsWhicheverWayItsLineRuns) {
  SlamMap map;
  const int id = SeenWall(&map, {0.0, 0.0}, {2.0, 0.0});
  map.walls[id].NoteCovered({0.0, 0.0}, {2.0, 0.0});
  // The same line the other way round (theta + pi), seen from x = 3 to 5.
  const double theta = map.walls[id].line.theta;
  const int reversed_id = map.AddWall({0.0, theta + std::numbers::pi}, true);
  Wall& reversed = map.walls[reversed_id];
  reversed.ExtendSeen({3.0, 0.0}, {5.0, 0.0});
  reversed.NoteCovered({3.0, 0.0}, {5.0, 0.0});
  reversed.NoteSightLine({4.1, -1.0}, {4.1, 1.0});
  Wall& wall = map.walls[id];
  wall.Absorb(reversed);
  const auto pieces = wall.CoveredPieces(1);
  ASSERT_EQ(pieces.size(), 2u);
  double low = 1e9, high = -1e9;  // the far piece's ends in x
  for (const auto& piece : pieces) {
    if (std::max(piece[0].x(), piece[1].x()) < 2.5) continue;
    low = std::min({low, piece[0].x(), piece[1].x()}), high = std::max({high, piece[0].x(), piece[1].x()});
  }
  EXPECT_NEAR(low, 3.0, 0.2);
  EXPECT_NEAR(high, 5.0, 0.2);
  EXPECT_NEAR(wall.SeenLength(), 5.0, 1e-9);
  // The sight line crossed at x = 4.1: its bin, counted along this wall's direction.
  const Eigen::Vector2d along(-std::sin(theta), std::cos(theta));
  EXPECT_EQ(wall.open_bins.count(static_cast<int>(std::floor(along.dot(Eigen::Vector2d(4.1, 0.0)) / Wall::kOpenBinM))), 1u);
}

TEST(RoomParts, AnInnerCornerOfTwoFreeWallsSplitsARoomInTwo) {
  // A 6 x 5.5 rectangle (x 0..6, y 0..5.5) holding an L: the walls x = 3.5 (y 3..5.5) and
  // y = 3 (x 3.5..6) cut off its top right quarter.
  SlamMap map;
  const int south = SeenWall(&map, {0, 0}, {6, 0}), east = SeenWall(&map, {6, 0}, {6, 5.5});
  const int north = SeenWall(&map, {6, 5.5}, {0, 5.5}), west = SeenWall(&map, {0, 5.5}, {0, 0});
  const int room_id = map.AddRoom({south, east, north, west});
  Room& room = map.rooms[room_id];
  EXPECT_EQ(map.Parts(room).size(), 1u);
  const int upright = SeenWall(&map, {3.5, 3.1}, {3.5, 5.4});
  const int across = SeenWall(&map, {3.6, 3.0}, {5.9, 3.0});
  room.free_walls = {upright, across};
  const auto parts = map.Parts(room);
  ASSERT_EQ(parts.size(), 2u);
  double area = 0.0;
  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (const auto& part : parts) {
    const auto c = map.Corners(part);
    polygons.push_back({c.begin(), c.end()});
    double twice = 0.0;
    for (int i = 0; i < 4; ++i) twice += c[i].x() * c[(i + 1) % 4].y() - c[(i + 1) % 4].x() * c[i].y();
    area += 0.5 * std::fabs(twice);
  }
  EXPECT_NEAR(area, 6 * 5.5 - 2.5 * 2.5, 1e-9);  // the quadrant beyond the corner is gone
  // The corner's quadrant is outside the room; the rest is inside.
  EXPECT_LT(map.InsideMargin(room, {5.0, 4.5}), 0.0);
  EXPECT_NEAR(map.InsideMargin(room, {1.0, 4.5}), 1.0, 1e-9);
  EXPECT_NEAR(map.InsideMargin(room, {5.0, 1.0}), 1.0, 1e-9);
  // The snapshot draws two parts of one room; the cut is virtual in the part it bounds.
  const MapSnapshot snapshot = map.Snapshot(room_id, "test");
  ASSERT_EQ(snapshot.rooms.size(), 2u);
  EXPECT_EQ(snapshot.rooms[1].id, room_id);
  EXPECT_EQ(snapshot.rooms[1].part, 1);
  EXPECT_EQ(snapshot.free_walls.size(), 2u);
  int cuts = 0;
  for (const auto& r : snapshot.rooms) {
    for (const auto& w : r.walls) cuts += !w.real;
  }
  EXPECT_EQ(cuts, 3);  // x = 3.5 bounds both parts, y = 3 one

  // Two walls that stop short of the room's sides (a cupboard's corner) make no inner corner.
  map.walls[across].seen_to = {4.5, 3.0};
  EXPECT_EQ(map.Parts(room).size(), 1u);
}

TEST(SplitOffVisit, AVisitOfTheWrongRoomGetsARoomOfItsOwn) {
  SlamMap map;
  const int wall = SeenWall(&map, {2, -3}, {2, 3});
  const int room = CreateRoom(&map, Pose2(), wall, RoomOptions{});
  auto add = [&](int k, bool object_first_seen_here) {
    Keyframe kf;
    kf.id = k;
    kf.room = room;
    kf.walls.push_back({wall, {2.0, 0.0}, 1});
    map.walls[wall].observers.push_back(k);
    if (object_first_seen_here) {
      Object object;
      object.id = static_cast<int>(map.objects.size());
      object.room = room;
      map.objects.push_back(object);
      map.rooms[room].objects.push_back(object.id);
    }
    const int o = static_cast<int>(map.objects.size()) - 1;
    kf.objects.push_back({o});
    map.objects[o].observers.push_back(k);
    map.keyframes.push_back(kf);
    map.rooms[room].keyframes.push_back(k);
  };
  add(0, true);  // the first visit, with an object
  add(1, false);
  map.rooms[room].active_from = 2;  // retired
  add(2, false);  // the visit that was not this room: the old wall and object, and a new object
  add(3, true);
  map.rooms[room].visits = 2;
  const int fresh = SplitOffVisit(&map, room, 2, Pose2(0.5, 0.0, 0.0), RoomOptions{});
  EXPECT_NE(fresh, room);
  EXPECT_EQ(map.rooms[room].keyframes, (std::vector<int>{0, 1}));
  EXPECT_EQ(map.rooms[fresh].keyframes, (std::vector<int>{2, 3}));
  EXPECT_EQ(map.rooms[room].active_from, 2u);
  EXPECT_EQ(map.rooms[room].visits, 1);
  for (const int k : {2, 3}) {
    EXPECT_EQ(map.keyframes[k].room, fresh);
    EXPECT_TRUE(map.keyframes[k].walls.empty()) << k;  // the old wall's measurements are gone
  }
  EXPECT_TRUE(map.keyframes[2].objects.empty());
  ASSERT_EQ(map.keyframes[3].objects.size(), 1u);  // the object first seen there stays, and moves
  EXPECT_EQ(map.objects[1].room, fresh);
  EXPECT_EQ(map.rooms[fresh].objects, std::vector<int>{1});
  EXPECT_EQ(map.rooms[room].objects, std::vector<int>{0});
  EXPECT_TRUE(map.Contains(map.rooms[fresh], {0.5, 0.0}));
  // The old landmarks no longer count the moved keyframes among their observers, so a graph of
  // the first visit, which brings in the landmarks' other observers, finds only real ones.
  EXPECT_EQ(map.walls[wall].observers, (std::vector<int>{0, 1}));
  EXPECT_EQ(map.objects[0].observers, (std::vector<int>{0, 1}));
  GraphSelection first_visit{{0}, {wall}, {}, {0}};
  EXPECT_NO_THROW(OptimiseGraph(&map, first_visit, SlamOptions{}.graph()));
}

// A rejected loop whose robot stays in the room: what the visit measured of the room's old
// landmarks goes, what it measured first stays.
TEST(DropLoopEvidence, TheVisitsMeasurementsOfOldLandmarksGoAndTheirCountsWithThem) {
  SlamMap map;
  const int old_wall = SeenWall(&map, {2, -3}, {2, 3});
  const int room = CreateRoom(&map, Pose2(), old_wall, RoomOptions{});
  const int new_wall = map.AddWall({3.0, M_PI / 2}, true);
  for (int k = 0; k < 4; ++k) {
    Keyframe kf;
    kf.id = k;
    kf.room = room;
    kf.walls.push_back({old_wall, {2.0, 0.0}, 1});
    ++map.walls[old_wall].observations;
    map.walls[old_wall].observers.push_back(k);
    if (k >= 2) {
      kf.walls.push_back({new_wall, {3.0, M_PI / 2}, 1});
      ++map.walls[new_wall].observations;
      map.walls[new_wall].observers.push_back(k);
    }
    map.keyframes.push_back(kf);
    map.rooms[room].keyframes.push_back(k);
  }
  DropLoopEvidence(&map, room, 2);
  EXPECT_EQ(map.keyframes[1].walls.size(), 1u);  // before the entry: untouched
  for (const int k : {2, 3}) {
    ASSERT_EQ(map.keyframes[k].walls.size(), 1u) << k;
    EXPECT_EQ(map.keyframes[k].walls[0].wall, new_wall);
  }
  EXPECT_EQ(map.walls[old_wall].observers, (std::vector<int>{0, 1}));
  EXPECT_EQ(map.walls[old_wall].observations, 2);
  EXPECT_EQ(map.walls[new_wall].observers, (std::vector<int>{2, 3}));
  EXPECT_EQ(map.walls[new_wall].observations, 2);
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
