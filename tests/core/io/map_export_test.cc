#include "core/io/map_export.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/error.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

using Json = nlohmann::json;

// A 4 x 3 m room: the south wall seen with a doorway from x = 1.5 to 2.5, the east wall real
// with no seen pieces, the north wall seen whole, the west wall virtual; a free wall and a chair.
MapSnapshot RoomWithADoor() {
  MapSnapshot map;
  map.method = "test";
  RoomSnapshot room;
  room.id = 2;
  room.polygon = {Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 3), Eigen::Vector2d(0, 3)};
  // Wall k runs from corner k-1 to corner k: west, south, east, north.
  room.walls[0] = {10, 0.0, M_PI, false, {}};
  room.walls[1] = {11, 0.0, -M_PI / 2, true,
                   {{Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0)}, {Eigen::Vector2d(2.5, 0), Eigen::Vector2d(4, 0)}}};
  room.walls[2] = {12, 4.0, 0.0, true, {}};
  room.walls[3] = {13, 3.0, M_PI / 2, true, {{Eigen::Vector2d(4, 3), Eigen::Vector2d(0, 3)}}};
  map.rooms.push_back(room);
  map.free_walls.push_back({20, 2, 2.0, 0.0, {2.0, 1.0}, {2.0, 2.0}, {}});
  map.objects.push_back({5, "chair", {1.0, 2.0}, 2, 7});
  map.current_room = 2;
  return map;
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(GeoJson, OneFeatureForEachRoomWallAndObjectWithTheirProperties) {
  const Json collection = Json::parse(MapToGeoJson(RoomWithADoor()));
  EXPECT_EQ(collection["type"], "FeatureCollection");
  std::map<std::string, std::vector<Json>> by_kind;
  for (const Json& feature : collection["features"]) {
    EXPECT_EQ(feature["type"], "Feature");
    by_kind[feature["properties"]["kind"]].push_back(feature);
  }
  ASSERT_EQ(by_kind["room"].size(), 1u);
  ASSERT_EQ(by_kind["wall"].size(), 5u);  // four sides and the free wall
  ASSERT_EQ(by_kind["object"].size(), 1u);

  const Json& room = by_kind["room"][0];
  EXPECT_EQ(room["geometry"]["type"], "Polygon");
  const Json ring = room["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring.front(), ring.back()) << "a closed ring";
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    twice += ring[i][0].get<double>() * ring[i + 1][1].get<double>() - ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  EXPECT_GT(twice, 0.0) << "counter-clockwise, as RFC 7946 asks";
  EXPECT_DOUBLE_EQ(room["properties"]["area_m2"].get<double>(), 12.0);
  EXPECT_EQ(room["properties"]["id"], 2);
  EXPECT_TRUE(room["properties"]["current"].get<bool>());

  std::map<int, Json> walls;
  for (const Json& wall : by_kind["wall"]) walls[wall["properties"]["id"].get<int>()] = wall;
  EXPECT_EQ(walls[11]["geometry"]["type"], "MultiLineString");
  EXPECT_EQ(walls[11]["geometry"]["coordinates"].size(), 2u) << "the doorway splits the south wall";
  EXPECT_EQ(walls[11]["geometry"]["coordinates"][1][0], Json::array({2.5, 0.0}));
  EXPECT_FALSE(walls[10]["properties"]["real"].get<bool>());
  EXPECT_EQ(walls[10]["geometry"]["coordinates"][0], Json::parse("[[0.0, 3.0], [0.0, 0.0]]")) << "its side";
  EXPECT_FALSE(walls[12]["properties"]["seen"].get<bool>());
  EXPECT_TRUE(walls[20]["properties"]["free"].get<bool>());
  EXPECT_EQ(walls[13]["properties"]["rooms"], Json::array({2}));

  const Json& chair = by_kind["object"][0];
  EXPECT_EQ(chair["geometry"]["type"], "Point");
  EXPECT_EQ(chair["geometry"]["coordinates"], Json::array({1.0, 2.0}));
  EXPECT_EQ(chair["properties"]["class"], "chair");
  EXPECT_EQ(chair["properties"]["observations"], 7);
}

TEST(OccupancyGrid, RoomsFreeSeenWallsOccupiedDoorwaysOpenTheRestUnknown) {
  const OccupancyGrid grid = RasteriseMap(RoomWithADoor(), 0.05, 0.5);
  const auto cell = [&](double x, double y) {
    const Eigen::Vector2i c = grid.CellOf({x, y});
    EXPECT_TRUE(c.x() >= 0 && c.x() < grid.width && c.y() >= 0 && c.y() < grid.height) << x << ", " << y;
    return grid.at(c.x(), c.y());
  };
  EXPECT_EQ(grid.width, 100);  // 4 m and 0.5 m either side, at 5 cm
  EXPECT_EQ(grid.height, 80);
  EXPECT_EQ(cell(1.0, 1.0), OccupancyGrid::kFree);
  EXPECT_EQ(cell(0.7, 0.01), OccupancyGrid::kOccupied) << "the south wall where seen";
  EXPECT_EQ(cell(2.0, 0.08), OccupancyGrid::kFree) << "its doorway";
  EXPECT_EQ(cell(3.99, 1.5), OccupancyGrid::kOccupied) << "a real wall with no pieces, along its side";
  EXPECT_EQ(cell(2.0, 2.99), OccupancyGrid::kOccupied);
  EXPECT_EQ(cell(0.08, 1.5), OccupancyGrid::kFree) << "a virtual wall is no obstacle";
  EXPECT_EQ(cell(2.0, 1.5), OccupancyGrid::kOccupied) << "the free wall";
  EXPECT_EQ(cell(-0.3, -0.3), OccupancyGrid::kUnknown);
  EXPECT_EQ(cell(4.3, 1.5), OccupancyGrid::kUnknown);
}

// A sliver of a room with a real diagonal wall 3 km long (a corner of nearly parallel walls, in a
// map.json that a fuzzer found took minutes): the wall's cells are found along it, the room's row
// by row, so the cost is what is drawn, not the box around it; what is drawn is every cell whose
// centre lies within the wall's half thickness, and the cells inside the sliver.
TEST(OccupancyGrid, ADiagonalWallAndASliverAreDrawnWhereTheyAreAndNowhereElse) {
  MapSnapshot map;
  RoomSnapshot room;
  const Eigen::Vector2d a(0, 0), b(3000, 300), c(0, 1);
  room.polygon = {a, b, c, Eigen::Vector2d(-0.5, 0.5)};
  for (int k = 0; k < 4; ++k) room.walls[k] = {k, 0.0, 0.0, k == 1, {}};  // wall 1 runs from a to b
  map.rooms.push_back(room);
  const OccupancyGrid grid = RasteriseMap(map, 0.1, 3.0);
  const Eigen::Vector2d along = (b - a).normalized(), across(-along.y(), along.x());
  for (double t : {1.0, 700.0, 1500.5, 2999.0}) {
    const Eigen::Vector2i on = grid.CellOf(a + t * along);
    EXPECT_EQ(grid.at(on.x(), on.y()), OccupancyGrid::kOccupied) << t;
    const Eigen::Vector2i off = grid.CellOf(a + t * along - 2.0 * across);  // 2 m outside the sliver
    EXPECT_EQ(grid.at(off.x(), off.y()), OccupancyGrid::kUnknown) << t;
  }
  const Eigen::Vector2i inside = grid.CellOf({100.0, 10.5});  // between the side a-b (y 10) and b-c (y 11)
  EXPECT_EQ(grid.at(inside.x(), inside.y()), OccupancyGrid::kFree);
  std::size_t occupied = 0;
  for (const std::uint8_t v : grid.cells) occupied += v == OccupancyGrid::kOccupied;
  const double cells_along = (b - a).norm() / 0.1;  // a band about one and a half cells wide
  EXPECT_GT(static_cast<double>(occupied), 0.9 * cells_along);
  EXPECT_LT(static_cast<double>(occupied), 4.0 * cells_along);
}

TEST(OccupancyGrid, WritesTheYamlAndThePgmThatMapServerReads) {
  testing::TempDir dir;
  const OccupancyGrid grid = RasteriseMap(RoomWithADoor(), 0.1, 0.5);
  WriteOccupancyGrid(dir / "plan.yaml", grid);
  std::map<std::string, std::string> yaml;
  std::istringstream lines(ReadAll(dir / "plan.yaml"));
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(':');
    ASSERT_NE(colon, std::string::npos) << line;
    yaml[line.substr(0, colon)] = line.substr(colon + 2);
  }
  EXPECT_EQ(yaml["image"], "plan.pgm");
  EXPECT_DOUBLE_EQ(std::stod(yaml["resolution"]), 0.1);
  EXPECT_EQ(yaml["negate"], "0");
  EXPECT_DOUBLE_EQ(std::stod(yaml["occupied_thresh"]), 0.65);
  EXPECT_DOUBLE_EQ(std::stod(yaml["free_thresh"]), 0.196);
  double ox = 0, oy = 0, yaw = 1;
  ASSERT_EQ(std::sscanf(yaml["origin"].c_str(), "[%lf, %lf, %lf]", &ox, &oy, &yaw), 3);
  EXPECT_NEAR(ox, -0.5, 1e-6);
  EXPECT_NEAR(oy, -0.5, 1e-6);
  // The PGM: P5, width height, 255, then the rows from the top.
  std::istringstream pgm(ReadAll(dir / "plan.pgm"));
  std::string magic, comment;
  int width = 0, height = 0, max = 0;
  pgm >> magic;
  pgm.ignore();
  if (pgm.peek() == '#') std::getline(pgm, comment);
  pgm >> width >> height >> max;
  pgm.ignore();
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(width, grid.width);
  EXPECT_EQ(height, grid.height);
  EXPECT_EQ(max, 255);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(width) * height);
  pgm.read(reinterpret_cast<char*>(cells.data()), static_cast<std::streamsize>(cells.size()));
  ASSERT_TRUE(pgm) << "the whole image";
  EXPECT_EQ(cells, grid.cells);
  // map_server's reading: a pixel's occupancy is (255 - p) / 255 with negate 0.
  const Eigen::Vector2i wall = grid.CellOf({0.7, 0.01}), room = grid.CellOf({1.0, 1.0});
  EXPECT_GT((255.0 - cells[wall.y() * width + wall.x()]) / 255.0, 0.65);
  EXPECT_LT((255.0 - cells[room.y() * width + room.x()]) / 255.0, 0.196);
}

TEST(MapExports, BadNamesAreInputErrorsAndWriteNothing) {
  testing::TempDir dir;
  EXPECT_THROW(WriteOccupancyGrid(dir / "plan.png", RasteriseMap(RoomWithADoor())), InputError);
  EXPECT_THROW(WritePointCloud(dir / "cloud.xyz", CloudPoints{}, "--cloud"), InputError);
  EXPECT_THROW(RasteriseMap(RoomWithADoor(), 0.0), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace roomslam
