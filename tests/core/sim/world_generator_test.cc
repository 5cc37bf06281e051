#include "core/sim/world_generator.h"

#include <gtest/gtest.h>

#include "core/common/polygon.h"

namespace roomslam {
namespace {

// Whether segments ab and cd cross (touching ends aside).
bool Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const Eigen::Vector2d u = q - p, v = r - p;
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  return d1 * d2 < -1e-12 && d3 * d4 < -1e-12;
}

// The robot's path goes through doorways only, and every waypoint lies in a room of the floor.
void ExpectDrivable(const World& world) {
  for (std::size_t i = 0; i + 1 < world.path.size(); ++i) {
    for (const WorldWall& wall : world.walls) {
      EXPECT_FALSE(Cross(world.path[i], world.path[i + 1], wall.from, wall.to))
          << "path segment " << i << " crosses the wall from " << wall.from.transpose() << " to " << wall.to.transpose();
    }
  }
  for (const Eigen::Vector2d& p : world.path) {
    bool inside = false;
    for (const WorldRoom& room : world.rooms) inside = inside || PolygonContains(room.polygon, p);
    EXPECT_TRUE(inside) << p.transpose();
  }
}

TEST(WorldGenerator, AFloorIsCorridorsJoinedEndToEnd) {
  GeneratedWorldOptions options;
  options.rooms = 23;
  options.rooms_per_corridor = 10;
  const World world = GenerateFloorWorld(options);
  int corridors = 0, rooms = 0;
  for (const WorldRoom& room : world.rooms) (room.name.rfind("corridor", 0) == 0 ? corridors : rooms) += 1;
  EXPECT_EQ(corridors, 3);
  EXPECT_EQ(rooms, 23);
  EXPECT_EQ(world.objects.size(), 23u * options.objects_per_room);
  ExpectDrivable(world);
  // The path reaches the last corridor and comes back along it, not along the whole floor.
  double far = 0.0;
  for (const auto& p : world.path) far = std::max(far, p.x());
  EXPECT_GT(far, 2 * 10 * options.min_room_width_m / 2);  // two full corridors before the last
  EXPECT_GT(world.path.back().x(), far / 2);
}

TEST(WorldGenerator, UpToOneCorridorsRoomsAFloorIsTheCorridorWorld) {
  GeneratedWorldOptions options;
  options.rooms = 6;
  options.rooms_per_corridor = 6;
  const World floor = GenerateFloorWorld(options), corridor = GenerateCorridorWorld(options);
  ASSERT_EQ(floor.walls.size(), corridor.walls.size());
  EXPECT_EQ(floor.path, corridor.path);
  ExpectDrivable(corridor);
}

}  // namespace
}  // namespace roomslam
