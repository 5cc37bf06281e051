// The exports read back by the tools' own readers: PCL for the clouds, a map_server-style
// parser for the grid, JSON for GeoJSON; each checked against the map it came from.

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "core/io/map_json.h"
#include "core/io/tum_trajectory.h"
#include "tests/integration/cli_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using testing::Contains;
using testing::RunRoomslam;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// map_server's reading of FILE.yaml and its PGM: occupancy of the cell holding a map point.
struct ReadGrid {
  double resolution = 0, origin_x = 0, origin_y = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> cells;
  explicit ReadGrid(const fs::path& yaml) {
    std::istringstream lines(ReadAll(yaml));
    std::string image;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("image: ", 0) == 0) image = line.substr(7);
      if (line.rfind("resolution: ", 0) == 0) resolution = std::stod(line.substr(12));
      if (line.rfind("origin: ", 0) == 0) std::sscanf(line.c_str(), "origin: [%lf, %lf", &origin_x, &origin_y);
    }
    std::istringstream pgm(ReadAll(yaml.parent_path() / image));
    std::string magic;
    int max = 0;
    pgm >> magic;
    pgm.ignore();
    while (pgm.peek() == '#') pgm.ignore(1 << 20, '\n');
    pgm >> width >> height >> max;
    pgm.ignore();
    cells.resize(static_cast<std::size_t>(width) * height);
    pgm.read(reinterpret_cast<char*>(cells.data()), static_cast<std::streamsize>(cells.size()));
    EXPECT_EQ(magic, "P5");
    EXPECT_TRUE(pgm) << "the PGM holds width x height cells";
  }
  // -1 outside, else map_server's occupancy probability (negate 0).
  double Occupancy(double x, double y) const {
    const int column = static_cast<int>(std::floor((x - origin_x) / resolution));
    const int row = height - 1 - static_cast<int>(std::floor((y - origin_y) / resolution));
    if (column < 0 || column >= width || row < 0 || row >= height) return -1;
    return (255.0 - cells[static_cast<std::size_t>(row) * width + column]) / 255.0;
  }
};

// One simulated sequence and a run with every export, shared by the tests below.
class Exports : public ::testing::Test {
 protected:
  // Made once for all the tests' processes; they read it and write elsewhere.
  static void SetUpTestSuite() {
    fixture_ = testing::SharedFixture("exports", [](const fs::path& dir) {
      const std::string world = std::string(ROOMSLAM_SOURCE_DIR) + "/assets/worlds/small_rooms.json";
      const fs::path seq = dir / "seq", out = dir / "out";
      ASSERT_EQ(RunRoomslam("simulate " + world + " -o " + seq.string() + " --width 160 --height 120 --rate 10").status, 0);
      const testing::Outcome run = RunRoomslam("run " + seq.string() + " -o " + out.string() + " --cloud " +
                                               (out / "cloud.ply").string() + " --grid " + (out / "grid.yaml").string() +
                                               " --geojson " + (out / "map.geojson").string());
      ASSERT_EQ(run.status, 0) << run.output;
      ASSERT_TRUE(Contains(run, "exported: " + (out / "grid.pgm").string())) << run.output;
    });
  }
  void SetUp() override { ASSERT_TRUE(fs::exists(fixture_ / ".complete")); }
  static fs::path seq() { return fixture_ / "seq"; }
  static fs::path out() { return fixture_ / "out"; }
  static inline fs::path fixture_;
  testing::TempDir dir_;  // this test's own outputs
};

TEST_F(Exports, TheCloudReadsInPclWithTheFloorLevelAndTheWallsWhereTheMapHasThem) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  ASSERT_EQ(pcl::io::loadPLYFile(out().string() + "/cloud.ply", cloud), 0);
  ASSERT_GT(cloud.size(), 20000u);
  const MapSnapshot map = ReadMapJson(out() / "map.json");
  // Placed with the right mounting and poses, the floor lies at z = 0.
  std::vector<double> floor;
  int wall_points = 0, near_a_wall = 0, coloured = 0;
  for (const auto& p : cloud) {
    coloured += (p.r != p.g || p.g != p.b);
    if (std::fabs(p.z) < 0.2) floor.push_back(std::fabs(p.z));
    if (p.z < 0.3 || p.z > 2.0) continue;
    ++wall_points;
    double nearest = 1e9;
    for (const RoomSnapshot& room : map.rooms) {
      for (const WallSnapshot& w : room.walls) {
        if (w.real) nearest = std::min(nearest, std::fabs(p.x * std::cos(w.theta) + p.y * std::sin(w.theta) - w.rho));
      }
    }
    near_a_wall += nearest < 0.1;
  }
  ASSERT_GT(floor.size(), 1000u);
  std::nth_element(floor.begin(), floor.begin() + floor.size() / 2, floor.end());
  EXPECT_LT(floor[floor.size() / 2], 0.02) << "median height of the floor points";
  // Furniture stands away from the walls; most of what is between 0.3 and 2 m is wall.
  EXPECT_GT(near_a_wall, wall_points / 2) << near_a_wall << " of " << wall_points;
  EXPECT_GT(coloured, static_cast<int>(cloud.size()) / 2) << "the colours came along";
}

TEST_F(Exports, TheGridHasTheTrajectoryFreeThroughTheDoorwaysAndTheWallsOccupied) {
  const ReadGrid grid(out() / "grid.yaml");
  EXPECT_DOUBLE_EQ(grid.resolution, 0.05);
  const auto trajectory = ReadTumTrajectory(out() / "trajectory.txt");
  int free = 0, occupied = 0;
  for (const StampedPose& pose : trajectory) {
    const double p = grid.Occupancy(pose.pose.translation().x(), pose.pose.translation().y());
    free += p >= 0 && p < 0.196;
    occupied += p > 0.65;
  }
  // The robot drove from room to room: wherever it went is free, doorways included.
  EXPECT_GT(free, static_cast<int>(0.98 * trajectory.size())) << free << " of " << trajectory.size();
  EXPECT_LT(occupied, static_cast<int>(0.01 * trajectory.size()) + 1);
  const long walls = std::count(grid.cells.begin(), grid.cells.end(), 0);
  EXPECT_GT(walls, 500);
}

TEST_F(Exports, GeoJsonHoldsEveryRoomWallAndObjectOfTheMap) {
  const Json collection = Json::parse(ReadAll(out() / "map.geojson"));
  const MapSnapshot map = ReadMapJson(out() / "map.json");
  std::size_t rooms = 0, objects = 0, walls = 0;
  for (const Json& feature : collection["features"]) {
    const std::string kind = feature["properties"]["kind"];
    rooms += kind == "room";
    objects += kind == "object";
    walls += kind == "wall";
  }
  EXPECT_EQ(rooms, map.rooms.size());
  EXPECT_EQ(objects, map.objects.size());
  std::set<int> wall_ids;
  for (const RoomSnapshot& room : map.rooms) {
    for (const WallSnapshot& w : room.walls) wall_ids.insert(w.id);
  }
  EXPECT_EQ(walls, wall_ids.size() + map.free_walls.size());
}

TEST_F(Exports, ExportOfTheFinishedRunWritesTheSameMapAndBadRequestsExitTwo) {
  const fs::path again = dir_ / "again";
  const testing::Outcome exported = RunRoomslam("export " + out().string() + " --cloud " + (again / "cloud.pcd").string() +
                                                " --grid " + (again / "grid.yaml").string() + " --geojson " +
                                                (again / "map.geojson").string());
  ASSERT_EQ(exported.status, 0) << exported.output;
  EXPECT_EQ(ReadAll(again / "grid.pgm"), ReadAll(out() / "grid.pgm"));
  EXPECT_EQ(ReadAll(again / "map.geojson"), ReadAll(out() / "map.geojson"));
  // The same cloud, read by PCL from PCD and PLY: export places the frames with trajectory.txt,
  // whose rounding moves a few points across a 2 cm voxel's border, so the clouds are compared
  // by the 10 cm cells they fill.
  pcl::PointCloud<pcl::PointXYZRGB> pcd, ply;
  ASSERT_EQ(pcl::io::loadPCDFile(again.string() + "/cloud.pcd", pcd), 0);
  ASSERT_EQ(pcl::io::loadPLYFile(out().string() + "/cloud.ply", ply), 0);
  EXPECT_NEAR(static_cast<double>(pcd.size()), static_cast<double>(ply.size()), 0.001 * ply.size());
  const auto cells = [](const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
    std::set<std::tuple<int, int, int>> filled;
    for (const auto& p : cloud) {
      filled.emplace(static_cast<int>(std::floor(p.x / 0.1)), static_cast<int>(std::floor(p.y / 0.1)),
                     static_cast<int>(std::floor(p.z / 0.1)));
    }
    return filled;
  };
  const auto pcd_cells = cells(pcd), ply_cells = cells(ply);
  std::size_t shared = 0;
  for (const auto& cell : pcd_cells) shared += ply_cells.count(cell);
  EXPECT_GT(shared, 0.999 * ply_cells.size()) << shared << " of " << ply_cells.size();
  EXPECT_EQ(pcd[0].rgb, ply[0].rgb) << "the first frame's first point, placed alike";

  const auto bad = RunRoomslam("export " + out().string() + " --cloud " + (again / "cloud.xyz").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(Contains(bad, "--cloud")) << bad.output;
  EXPECT_FALSE(fs::exists(again / "cloud.xyz"));
  const auto nothing = RunRoomslam("export " + out().string());
  EXPECT_EQ(nothing.status, 2);
  EXPECT_TRUE(Contains(nothing, "nothing to write")) << nothing.output;
  const auto no_map = RunRoomslam("export " + seq().string() + " --geojson " + (again / "x.geojson").string());
  EXPECT_EQ(no_map.status, 2);
  EXPECT_TRUE(Contains(no_map, "map.json")) << no_map.output;
  // A run refuses a bad export before it maps anything, and leaves OUT as it was.
  const std::string before = ReadAll(out() / "map.json");
  const auto bad_run = RunRoomslam("run " + seq().string() + " -o " + out().string() + " --grid " +
                                   (out() / "grid.png").string());
  EXPECT_EQ(bad_run.status, 2);
  EXPECT_TRUE(Contains(bad_run, "--grid")) << bad_run.output;
  EXPECT_EQ(ReadAll(out() / "map.json"), before);
}

// What an Ogg Theora file says of itself: the picture size from the identification header and
// the frame count from the last page's granule position.
struct TheoraFile {
  int width = 0, height = 0;
  long frames = -1;
  explicit TheoraFile(const std::string& bytes) {
    int shift = 0;
    for (std::size_t at = 0; at + 27 <= bytes.size();) {
      if (bytes.compare(at, 4, "OggS") != 0) return;  // not a page: malformed
      std::int64_t granule = 0;
      std::memcpy(&granule, bytes.data() + at + 6, 8);
      const int segments = static_cast<unsigned char>(bytes[at + 26]);
      std::size_t length = 0;
      for (int k = 0; k < segments; ++k) length += static_cast<unsigned char>(bytes[at + 27 + k]);
      const std::size_t data = at + 27 + segments;
      const auto u = [&](std::size_t i) { return static_cast<unsigned char>(bytes[data + i]); };
      if (length >= 42 && bytes.compare(data, 7, "\x80theora") == 0) {
        width = (u(14) << 16) | (u(15) << 8) | u(16);
        height = (u(17) << 16) | (u(18) << 8) | u(19);
        shift = ((u(40) & 0x03) << 3) | (u(41) >> 5);
      } else if (granule >= 0 && width > 0) {
        frames = static_cast<long>((granule >> shift) + (granule & ((std::int64_t{1} << shift) - 1)));
      }
      at = data + length;
    }
  }
};

TEST_F(Exports, TheVideoHasEveryNthFrameOfTheRunAtTheSnapshotsSize) {
  const fs::path video_out = dir_ / "video";
  const testing::Outcome run = RunRoomslam("run " + seq().string() + " -o " + video_out.string() + " --video " +
                                           (video_out / "run.ogv").string() + " --video-every 25");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto frames = ReadTumTrajectory(video_out / "trajectory.txt").size();
  const TheoraFile video(ReadAll(video_out / "run.ogv"));
  EXPECT_EQ(video.width, 960);
  EXPECT_EQ(video.height, 720);
  // Frames 0, 25, 50, ...; the granule counts from 1 (Theora 3.2.1) or 0.
  const long expected = static_cast<long>((frames - 1) / 25 + 1);
  EXPECT_GE(video.frames, expected - 1);
  EXPECT_LE(video.frames, expected);
  const auto bad = RunRoomslam("run " + seq().string() + " -o " + (dir_ / "bad_video").string() + " --video x.mp4");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(Contains(bad, "Ogg Theora")) << bad.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad_video"));
}

}  // namespace
}  // namespace roomslam
