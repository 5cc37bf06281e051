#include "core/io/map_json.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

TEST(MapJson, RoundTripsAMap) {
  MapSnapshot map;
  map.method = "test";
  RoomSnapshot room;
  room.id = 3;
  room.corridor = true;
  for (int k = 0; k < 4; ++k) {
    room.walls[k] = {10 + k, 1.0 + k, 0.5 * k, k % 2 == 0, {}};
    room.polygon[k] = Eigen::Vector2d(k, -k);
  }
  room.walls[2].seen = {{Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.5, 1.0)},
                        {Eigen::Vector2d(2.5, 1.0), Eigen::Vector2d(4.0, 1.0)}};
  map.rooms.push_back(room);
  room.part = 1;  // a second part of the same room
  map.rooms.push_back(room);
  map.free_walls.push_back({17, 3, 3.5, 0.7854, {3.5, -4.0}, {5.0, -2.5}, {{Eigen::Vector2d(3.5, -4.0), Eigen::Vector2d(4.0, -3.5)}}});
  map.source_sequence = "/data/seq";
  map.source_trajectory_frame = "camera";
  map.objects.push_back({0, "chair", {1.5, 2.5}, 3, 12});
  map.loop_closures.push_back({812, 5, 1});
  testing::TempDir dir;
  WriteMapJson(dir / "map.json", map);
  const MapSnapshot read = ReadMapJson(dir / "map.json");
  ASSERT_EQ(read.rooms.size(), 2u);
  EXPECT_EQ(read.rooms[1].part, 1);
  ASSERT_EQ(read.free_walls.size(), 1u);
  EXPECT_EQ(read.free_walls[0].room, 3);
  EXPECT_EQ(read.free_walls[0].to, Eigen::Vector2d(5.0, -2.5));
  EXPECT_TRUE(read.rooms[0].corridor);
  EXPECT_EQ(read.rooms[0].walls[2].id, 12);
  EXPECT_TRUE(read.rooms[0].walls[2].real);
  EXPECT_FALSE(read.rooms[0].walls[1].real);
  EXPECT_EQ(read.rooms[0].polygon[3], Eigen::Vector2d(3, -3));
  ASSERT_EQ(read.rooms[0].walls[2].seen.size(), 2u);
  EXPECT_EQ(read.rooms[0].walls[2].seen[1][0], Eigen::Vector2d(2.5, 1.0));
  ASSERT_EQ(read.free_walls[0].seen.size(), 1u);
  EXPECT_EQ(read.free_walls[0].seen[0][1], Eigen::Vector2d(4.0, -3.5));
  EXPECT_EQ(read.source_sequence, "/data/seq");
  EXPECT_EQ(read.source_trajectory_frame, "camera");
  EXPECT_EQ(read.objects.at(0).class_name, "chair");
  EXPECT_EQ(read.objects[0].observations, 12);
  EXPECT_EQ(read.loop_closures.at(0).frame, 812);
  EXPECT_EQ(MapToJson(read), MapToJson(map));
}

TEST(MapJson, ARoomNeedsFourWalls) {
  testing::TempDir dir;
  testing::WriteText(dir / "m.json", R"({"format": "roomslam-map/1", "objects": [],
      "rooms": [{"id": 0, "walls": [], "polygon": []}]})");
  try {
    ReadMapJson(dir / "m.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'rooms[0].walls'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace roomslam
