#include "core/sim/raycaster.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/pose2.h"

namespace roomslam {
namespace {

// A long wall across the x axis at x = 2.1, a glass wall behind the robot, one box to the left.
World TestWorld() {
  World world;
  world.walls.push_back({{2.1, -10.0}, {2.1, 10.0}, 2.5, false});
  world.walls.push_back({{-3.0, -10.0}, {-3.0, 10.0}, 2.5, true});
  world.objects.push_back({"chair", {1.0, 1.0}, {0.4, 0.4, 0.9}, 0.0});
  world.path = {{0, 0}, {1, 0}};
  return world;
}

SensorSetup TestSensor() {
  SensorSetup sensor;
  sensor.camera = {100.0, 100.0, 79.5, 59.5, 160, 120, 5000.0};
  sensor.camera_in_base = LevelForwardCamera(0.1, 1.0);
  return sensor;
}

TEST(Raycaster, DepthIsTheDistanceAlongTheOpticalAxis) {
  const World world = TestWorld();
  const Raycaster raycaster(world, TestSensor());
  RaycastImage image;
  raycaster.Render(Pose2(0, 0, 0), &image);
  // The camera is 0.1 m ahead of the base: the wall is 2.0 m away along the optical axis, in
  // every pixel that sees it, not only the centre (depth is z, not the ray length).
  for (const int u : {10, 79, 150}) {
    const float depth = image.depth[60 * image.width + u];
    EXPECT_NEAR(depth, 2.0, 1e-5) << "column " << u;
  }
  EXPECT_EQ(image.object[60 * image.width + 79], -1);
}

TEST(Raycaster, FloorAndCeilingBelowAndAboveTheWall) {
  const World world = TestWorld();
  const Raycaster raycaster(world, TestSensor());
  RaycastImage image;
  raycaster.Render(Pose2(0, 0, 0), &image);
  // Row 119 looks down at slope (119 - 59.5) / 100 = 0.595: the floor 1.0 m below is reached at
  // 1.0 / 0.595 m, before the wall.
  EXPECT_NEAR(image.depth[119 * image.width + 100], 1.0 / 0.595, 1e-4);
  // Row 0 looks up at slope 0.595: at 2.0 m it is 1.19 m above the camera, below the wall's top
  // (1.5 m above the camera), so the wall is hit, not the ceiling.
  EXPECT_NEAR(image.depth[0 * image.width + 100], 2.0, 1e-5);
}

TEST(Raycaster, GlassGivesNoReadingAndObjectsAreLabelled) {
  const World world = TestWorld();
  const Raycaster raycaster(world, TestSensor());
  RaycastImage image;
  raycaster.Render(Pose2(0, 0, M_PI), &image);  // facing the glass wall
  EXPECT_EQ(image.depth[60 * image.width + 79], 0.0f);
  raycaster.Render(Pose2(1.0, 0.0, M_PI / 2), &image);  // the chair is 1 m to the left: ahead now
  // Row 90 looks down at slope 0.305 and meets the chair's front face (0.7 m ahead of the
  // camera, which is 0.1 m ahead of the base) at height 0.79 m, below its 0.9 m top.
  const int front = 90 * image.width + 79;
  EXPECT_EQ(image.object[front], 0);
  EXPECT_NEAR(image.depth[front], 1.0 - 0.2 - 0.1, 1e-5);
  // Row 70 looks down at only 0.105: it passes over the front edge and meets the top at 0.9 m.
  const int top = 70 * image.width + 79;
  EXPECT_EQ(image.object[top], 0);
  EXPECT_NEAR(image.depth[top], 0.1 / 0.105, 1e-5);
}

TEST(Raycaster, APitchedCameraSeesTheWallAndTheFloorAlongItsTiltedRays) {
  SensorSetup sensor = TestSensor();
  const double pitch = 10.0 * kDegree;  // looking down
  sensor.camera_in_base = CameraFromBodyPose(0.1, 0.0, 1.0, 0.0, 10.0, 0.0);
  const World world = TestWorld();
  RaycastImage image;
  Raycaster(world, sensor).Render(Pose2(0, 0, 0), &image);
  // The optical axis runs 2.0 m forward to the wall, dropping 2.0 tan(10 deg) = 0.35 m: it meets
  // the wall at optical depth 2.0 / cos(10 deg). (Pixel (79.5, 59.5) is the axis; columns 79
  // and 80 straddle it.)
  EXPECT_NEAR(0.5 * (image.depth[59 * image.width + 79] + image.depth[60 * image.width + 80]),
              2.0 / std::cos(pitch), 0.01);
  // Row 119, centre column: the ray is the axis plus 0.595 of the camera's down axis,
  // (cos p - 0.595 sin p, 0, -sin p - 0.595 cos p) per unit of depth: the floor 1.0 m below is
  // reached at depth 1 / (sin p + 0.595 cos p), 0.47 m ahead of the camera, before the wall.
  const double y = (119 - 59.5) / 100.0;
  EXPECT_NEAR(image.depth[119 * image.width + 79], 1.0 / (std::sin(pitch) + y * std::cos(pitch)), 1e-4);
}

TEST(Raycaster, ARolledCameraSeesAVerticalWallAtOneDepth) {
  // Rolled 20 degrees (right side down), the optical axis stays level: every pixel that sees the
  // wall across the axis sees it at the same depth, 2.0 m, while the floor comes up higher in
  // the image on the right than on the left.
  SensorSetup sensor = TestSensor();
  sensor.camera_in_base = CameraFromBodyPose(0.1, 0.0, 1.0, 20.0, 0.0, 0.0);
  const World world = TestWorld();
  RaycastImage image;
  Raycaster(world, sensor).Render(Pose2(0, 0, 0), &image);
  int wall = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const float depth = image.depth[static_cast<std::size_t>(v) * image.width + u];
      if (std::fabs(depth - 2.0f) < 1e-4f) ++wall;
    }
  }
  EXPECT_GT(wall, image.width * image.height / 3);
  auto wall_foot_row = [&](int u) {  // the lowest row that sees the wall in column u
    for (int v = image.height - 1; v >= 0; --v) {
      if (std::fabs(image.depth[static_cast<std::size_t>(v) * image.width + u] - 2.0f) < 1e-4f) return v;
    }
    return -1;
  };
  // The wall's foot is 1.0 m below the camera at 2.0 m: the line v - 59.5 = 50 - (u - 79.5) tan(20)
  // in the rolled image (columns right of the chair, which stands to the left).
  for (const int u : {79, 110, 150}) {
    EXPECT_NEAR(wall_foot_row(u), 59.5 + 50.0 / std::cos(20.0 * kDegree) - (u - 79.5) * std::tan(20.0 * kDegree), 1.5)
        << "column " << u;
  }
}

}  // namespace
}  // namespace roomslam
