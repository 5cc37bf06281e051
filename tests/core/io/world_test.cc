#include "core/io/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/assets.h"
#include "core/common/error.h"
#include "core/eval/map_evaluation.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

// Expects ParseWorld to fail with a message containing every fragment.
void ExpectError(const std::string& json, std::initializer_list<const char*> fragments) {
  try {
    ParseWorld(json, "w.json");
    FAIL() << "no error for " << json;
  } catch (const InputError& error) {
    for (const char* fragment : fragments) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << error.what() << " lacks " << fragment;
    }
  }
}

TEST(World, ParsesTheExampleWithDefaults) {
  const World world = ParseWorld(testing::kBoxWorldJson, "box.json");
  EXPECT_EQ(world.name, "box");
  ASSERT_EQ(world.walls.size(), 5u);
  EXPECT_DOUBLE_EQ(world.walls[0].height, 2.5);
  EXPECT_FALSE(world.walls[0].glass);
  ASSERT_EQ(world.objects.size(), 2u);
  EXPECT_EQ(world.objects[1].class_name, "dining table");
  EXPECT_DOUBLE_EQ(world.objects[1].yaw, 0.0);
  EXPECT_EQ(world.path.size(), 4u);
  EXPECT_EQ(world.rooms.at(0).polygon.size(), 4u);
}

TEST(World, RoundTripsThroughJson) {
  const World world = ParseWorld(testing::kBoxWorldJson, "box.json");
  const World again = ParseWorld(WorldToJson(world), "copy.json");
  EXPECT_EQ(WorldToJson(again), WorldToJson(world));
}

TEST(World, ClutterTakesAnyClassNameAndRoundTrips) {
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "walls": [],
      "objects": [{"class": "cupboard", "clutter": true, "position": [1, 2], "size": [1, 0.5, 1.8]},
                  {"class": "chair", "position": [0, 0], "size": [0.5, 0.5, 0.9]}],
      "path": [[0, 0], [1, 0]]})",
                                 "w.json");
  ASSERT_EQ(world.objects.size(), 2u);
  EXPECT_TRUE(world.objects[0].clutter);
  EXPECT_FALSE(world.objects[1].clutter);
  const World again = ParseWorld(WorldToJson(world), "copy.json");
  EXPECT_TRUE(again.objects[0].clutter);
  EXPECT_EQ(again.objects[0].class_name, "cupboard");
  EXPECT_FALSE(again.objects[1].clutter);
}

TEST(World, DetectionCountsRoundTripAndMustNotBeNegative) {
  const std::string text = R"({"format": "roomslam-world/1", "walls": [],
      "objects": [{"class": "chair", "position": [0, 0], "size": [0.5, 0.5, 0.9], "detections": 12},
                  {"class": "sofa", "position": [2, 0], "size": [1.8, 0.8, 0.8]}],
      "path": [[0, 0], [1, 0]]})";
  const World world = ParseWorld(text, "w.json");
  EXPECT_EQ(world.objects[0].detected_frames, 12);
  EXPECT_FALSE(world.objects[1].detected_frames);
  const World again = ParseWorld(WorldToJson(world), "copy.json");
  EXPECT_EQ(again.objects[0].detected_frames, 12);
  EXPECT_FALSE(again.objects[1].detected_frames);
  std::string negative = text;
  negative.replace(negative.find("12"), 2, "-3");
  ExpectError(negative, {"w.json", "'objects[0].detections'", "0 or more"});
}

TEST(World, NamesTheKeyOfEveryMistake) {
  ExpectError("{", {"w.json", "not valid JSON", "line 1"});
  ExpectError(R"({"format": "roomslam-world/2", "walls": [], "path": [[0,0],[1,0]]})",
              {"w.json", "'format'", "roomslam-world/1"});
  ExpectError(R"({"format": "roomslam-world/1", "path": [[0,0],[1,0]]})", {"'walls'", "missing"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [{"from": [0,0], "to": [1]}],
                  "path": [[0,0],[1,0]]})",
              {"'walls[0].to'", "2 numbers"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [{"from": [0,0], "to": [1,0], "height": -1}],
                  "path": [[0,0],[1,0]]})",
              {"'walls[0].height'", "positive"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [],
                  "objects": [{"class": "spaceship", "position": [0,0], "size": [1,1,1]}],
                  "path": [[0,0],[1,0]]})",
              {"'objects[0].class'", "spaceship", "COCO", "clutter"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [],
                  "objects": [{"class": "cupboard", "clutter": "yes", "position": [0,0], "size": [1,1,1]}],
                  "path": [[0,0],[1,0]]})",
              {"'objects[0].clutter'"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [], "path": [[0,0]]})",
              {"'path'", "at least 2"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [], "path": [[0,0],[0,0]]})",
              {"'path[1]'", "repeats"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [], "path": [[0,"x"],[1,0]]})",
              {"'path[0][1]'", "number"});
}

// Numbers a double cannot hold, and positions and sizes beyond what a building has.
TEST(World, NumbersOutOfRangeNameTheLineOrKey) {
  ExpectError("{\"format\": \"roomslam-world/1\",\n \"walls\": [],\n \"path\": [[0, 1e999], [1, 0]]}",
              {"w.json:3: a number out of range", "1e999"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [], "path": [[0,0],[1e9,0]]})",
              {"'path[1][0]'", "[-100000.0, 100000.0]"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [{"from": [0,0], "to": [1,0], "height": 1e9}],
                  "path": [[0,0],[1,0]]})",
              {"'walls[0].height'", "at most 1000"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [],
                  "objects": [{"class": "chair", "position": [0,0], "size": [1,1e6,1]}],
                  "path": [[0,0],[1,0]]})",
              {"'objects[0].size'", "at most 1000"});
  ExpectError(R"({"format": "roomslam-world/1", "walls": [],
                  "objects": [{"class": "chair", "position": [0,0], "size": [1,1,1], "yaw": 1e300}],
                  "path": [[0,0],[1,0]]})",
              {"'objects[0].yaw'"});
}

TEST(World, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadWorld("/nonexistent/world.json"), InputError);
}

TEST(World, BundledWorldsParseAndHaveRoomsObjectsAndPaths) {
  for (const char* name : {"worlds/demo.json", "worlds/l_shape.json", "worlds/ring.json", "worlds/suite.json",
                           "worlds/t_junction.json", "worlds/hall.json", "worlds/small_rooms.json",
                           "worlds/home.json", "worlds/open_plan.json", "worlds/corridor40.json",
                           "worlds/studio.json", "worlds/room_in_room.json", "worlds/diagonal_hall.json"}) {
    const World world = ParseWorld(std::string(BundledAsset(name)), name);
    EXPECT_GE(world.rooms.size(), 3u) << name;
    EXPECT_GE(world.objects.size(), 6u) << name;
    EXPECT_GE(world.path.size(), 10u) << name;
    // The path starts inside a room and every waypoint lies in one (rooms of any shape).
    for (const Eigen::Vector2d& p : world.path) {
      EXPECT_TRUE(std::any_of(world.rooms.begin(), world.rooms.end(),
                              [&](const WorldRoom& r) { return PolygonContains(r.polygon, p); }))
          << name << ": " << p.transpose();
    }
  }
}

TEST(World, TheWorldsMadeToBreakRectangularRoomsHaveWhatTheyAreFor) {
  // home: an L-shaped room (six corners) and a room with a diagonal wall; a 2 x 2 m room.
  const World home = ParseWorld(std::string(BundledAsset("worlds/home.json")), "home.json");
  std::vector<std::size_t> corners;
  double smallest = 1e9;
  for (const WorldRoom& r : home.rooms) corners.push_back(r.polygon.size()), smallest = std::min(smallest, PolygonArea(r.polygon));
  EXPECT_NE(std::find(corners.begin(), corners.end(), 6u), corners.end());
  EXPECT_NE(std::find(corners.begin(), corners.end(), 5u), corners.end());
  EXPECT_NEAR(smallest, 4.0, 1e-9);
  // open_plan: a 12 x 8 m room; corridor40: a 40 m corridor.
  const World open = ParseWorld(std::string(BundledAsset("worlds/open_plan.json")), "open_plan.json");
  EXPECT_NEAR(PolygonArea(open.rooms[0].polygon), 96.0, 1e-9);
  const World corridor = ParseWorld(std::string(BundledAsset("worlds/corridor40.json")), "corridor40.json");
  EXPECT_NEAR(PolygonArea(corridor.rooms[0].polygon), 80.0, 1e-9);
  // studio: turned 20 degrees off the axes, with clutter too tall to see over (2 m) in it.
  const World studio = ParseWorld(std::string(BundledAsset("worlds/studio.json")), "studio.json");
  const Eigen::Vector2d first_wall = studio.walls[0].to - studio.walls[0].from;
  EXPECT_NEAR(std::atan2(first_wall.y(), first_wall.x()), 0.35, 1e-3);
  EXPECT_TRUE(std::any_of(studio.objects.begin(), studio.objects.end(),
                          [](const WorldObject& o) { return o.clutter && o.size.z() >= 2.0; }));
  // room_in_room: a study whose outline lies within the living room's bounds, the living room a U
  // around it (eight corners).
  const World nested = ParseWorld(std::string(BundledAsset("worlds/room_in_room.json")), "room_in_room.json");
  ASSERT_EQ(nested.rooms.size(), 4u);
  EXPECT_EQ(nested.rooms[1].polygon.size(), 8u);
  for (const Eigen::Vector2d& corner : nested.rooms[2].polygon) {
    EXPECT_TRUE(corner.x() >= 0.0 && corner.x() <= 9.0 && corner.y() >= 0.0 && corner.y() <= 7.0);
  }
  // diagonal_hall: one wall at 45 degrees, every other square to the axes, and the robot starts
  // facing it.
  const World diagonal = ParseWorld(std::string(BundledAsset("worlds/diagonal_hall.json")), "diagonal_hall.json");
  int slanted = 0;
  Eigen::Vector2d slant = Eigen::Vector2d::Zero();
  for (const WorldWall& w : diagonal.walls) {
    const Eigen::Vector2d d = (w.to - w.from).normalized();
    if (std::fabs(d.x()) > 1e-9 && std::fabs(d.y()) > 1e-9) ++slanted, slant = d;
  }
  EXPECT_EQ(slanted, 1);
  EXPECT_NEAR(std::fabs(slant.x()), std::sqrt(0.5), 1e-9);
  const Eigen::Vector2d heading = (diagonal.path[1] - diagonal.path[0]).normalized();
  EXPECT_NEAR(std::fabs(heading.dot(slant)), 0.0, 1e-9);
}

}  // namespace
}  // namespace roomslam
