#include "core/frontend/floor_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/common/pose2.h"
#include "core/io/sequence.h"
#include "core/io/world.h"
#include "core/sim/raycaster.h"
#include "core/sim/simulator.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

// A room with a table in the camera's view: its top is a horizontal plane too, nearer the camera.
World Room() {
  World world;
  world.walls = {{{0, 0}, {8, 0}, 2.5, false}, {{8, 0}, {8, 6}, 2.5, false},
                 {{8, 6}, {0, 6}, 2.5, false}, {{0, 6}, {0, 0}, 2.5, false}};
  world.objects.push_back({"dining table", {3.5, 3.0}, {1.0, 1.2, 0.75}, 0.0});
  world.path = {{1, 1}, {2, 1}};
  return world;
}

SensorSetup Camera(double height, double pitch_deg, double roll_deg) {
  SensorSetup sensor;
  sensor.camera = {262.5, 262.5, 159.5, 119.5, 320, 240, 5000.0};
  sensor.camera_in_base = CameraFromBodyPose(0.1, 0.0, height, roll_deg, pitch_deg, 0.0);
  return sensor;
}

DepthImage Render(const World& world, const SensorSetup& sensor, const Pose2& pose) {
  RaycastImage truth;
  Raycaster(world, sensor).Render(pose, &truth);
  DepthImage depth{truth.width, truth.height, {}};
  for (const float z : truth.depth) depth.pixels.push_back(QuantizeDepth(z, sensor.camera.depth_factor));
  return depth;
}

TEST(FloorFit, FindsHeightPitchAndRollOfATiltedCamera) {
  const World world = Room();
  for (const auto& [height, pitch, roll] : {std::tuple{0.6, 6.0, 0.0}, std::tuple{1.0, 0.0, 0.0},
                                            std::tuple{0.6, 12.0, -4.0}, std::tuple{1.2, 15.0, 5.0}}) {
    const SensorSetup sensor = Camera(height, pitch, roll);
    // Facing the table from 1.4 m: the floor shows in front of it and on both sides; seen from
    // above, its top is a plane nearer the camera than the floor.
    const auto fit = FitFloor(Render(world, sensor, Pose2(1.5, 3.0, 0.0)), sensor.camera, {});
    ASSERT_TRUE(fit) << height << " " << pitch << " " << roll;
    EXPECT_NEAR(fit->height_m, height, 0.005) << pitch << " " << roll;
    EXPECT_NEAR(fit->pitch_deg, pitch, 0.1) << height << " " << roll;
    EXPECT_NEAR(fit->roll_deg, roll, 0.1) << height << " " << pitch;
    EXPECT_GT(fit->inliers, fit->points / 20);
  }
}

TEST(FloorFit, APlaneLaidThroughCornersIsNotTheFloor) {
  // A wide table 1.4 m ahead of a level camera 1.0 m up hides the floor (seen from 2.2 m on):
  // what is left that is nearly level is the table top and planes that RANSAC lays, tilted
  // 30 degrees, through the table's edge and the foot of the wall. Those are strips, not floors.
  World world = Room();
  world.objects.front().size = {1.2, 2.5, 0.75};
  const SensorSetup sensor = Camera(1.0, 0.0, 0.0);
  // Few RANSAC iterations make such planes likely (200 gave one here).
  for (const int iterations : {100, 200, 1000}) {
    FloorFitOptions options;
    options.ransac_iterations = iterations;
    const auto fit = FitFloor(Render(world, sensor, Pose2(1.5, 3.0, 0.0)), sensor.camera, options);
    if (!fit) continue;
    EXPECT_NEAR(fit->pitch_deg, 0.0, 1.0) << iterations;
    EXPECT_NEAR(fit->roll_deg, 0.0, 1.0) << iterations;
  }
}

TEST(FloorFit, NoFloorInViewGivesNone) {
  const World world = Room();
  SensorSetup sensor = Camera(1.0, -20.0, 0.0);  // looking up, at a wall 0.4 m ahead
  EXPECT_FALSE(FitFloor(Render(world, sensor, Pose2(7.5, 3.0, 0.0)), sensor.camera, {}));
  EXPECT_FALSE(FitFloor(DepthImage{320, 240, std::vector<std::uint16_t>(320 * 240, 0)}, sensor.camera, {}));
}

TEST(FloorCalibration, ASimulatedSequenceGivesItsMountingAndBadOnesAreRefused) {
  testing::TempDir dir;
  SimulatorOptions options;
  options.width = 160, options.height = 120, options.rate_hz = 2.0;
  options.camera_height_m = 0.6, options.camera_pitch_deg = 6.0, options.camera_roll_deg = 2.0;
  Simulate(ParseWorld(testing::kBoxWorldJson, "box.json"), dir / "seq", options);
  const Sequence sequence = Sequence::Open(dir / "seq", {});
  const FloorCalibration c = CalibrateFromFloor(sequence);
  EXPECT_NEAR(c.height_m, 0.6, 0.01);
  EXPECT_NEAR(c.pitch_deg, 6.0, 0.2);
  EXPECT_NEAR(c.roll_deg, 2.0, 0.2);
  EXPECT_LT(c.pitch_spread_deg, 0.2);
  EXPECT_GE(c.frames_used, c.frames_tried / 2);
  // The mounting found is the simulator's: x kept from sequence.json, the rest from the floor.
  const Eigen::Isometry3d truth = sequence.sensor().camera_in_base;
  EXPECT_LT((c.camera_in_base.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(Eigen::AngleAxisd(c.camera_in_base.linear().transpose() * truth.linear()).angle(), 0.2 * kDegree);

  // Wrong depth units: nothing is within reach, so no floor.
  FloorFitOptions strict;
  strict.max_depth_m = 0.3;
  EXPECT_THROW(CalibrateFromFloor(sequence, strict), InputError);
}

}  // namespace
}  // namespace roomslam
