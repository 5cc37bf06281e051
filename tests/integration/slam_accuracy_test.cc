// End-to-end: simulate worlds at the default noise models, run RoomSLAM, and hold the result to
// the accuracy the method must reach: trajectory error, rooms, objects, graph size, at both the
// default 640x480 and 320x240.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/common/assets.h"
#include "core/eval/map_evaluation.h"
#include "core/eval/trajectory_error.h"
#include "core/frontend/floor_calibration.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/sim/simulator.h"
#include "core/sim/world_generator.h"
#include "core/slam/room_slam.h"
#include "tests/integration/accuracy_bounds.h"
#include "tests/integration/map_sequence.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

struct Scenario {
  std::string name;
  World world;
};

void PrintTo(const Scenario& scenario, std::ostream* out) { *out << scenario.name; }

std::vector<Scenario> Scenarios() {
  std::vector<Scenario> scenarios;
  for (const std::string& name : testing::FirstBundledWorlds()) {
    const std::string asset = "worlds/" + name + ".json";
    scenarios.push_back({name, ParseWorld(std::string(BundledAsset(asset)), asset)});
  }
  GeneratedWorldOptions three;
  three.rooms = 3;
  three.seed = 7;
  three.rotation_rad = 0.6;  // walls at no convenient angle
  scenarios.push_back({"corridor_3_rotated", GenerateCorridorWorld(three)});
  GeneratedWorldOptions five;
  five.rooms = 5;
  five.seed = 21;
  five.corridor_width_m = 1.8;
  five.min_room_width_m = 3.5;
  scenarios.push_back({"corridor_5_narrow", GenerateCorridorWorld(five)});
  GeneratedWorldOptions wide;  // a 3 m corridor with 4 m x 5 m rooms off both sides
  wide.rooms = 4;
  wide.seed = 5;
  wide.corridor_width_m = 3.0;
  wide.room_depth_m = 5.0;
  wide.min_room_width_m = wide.max_room_width_m = 4.0;
  scenarios.push_back({"corridor_4_wide", GenerateCorridorWorld(wide)});
  return scenarios;
}

using testing::Outcome;

struct ImageSize {
  int width = 320, height = 240;
};

struct Camera {  // the simulator's mounting, and whether the run finds it from the floor
  double height_m = 1.0, pitch_deg = 0.0, roll_deg = 0.0;
  bool calibrate = false;  // sequence.json then says "level, 1 m up", as a placeholder would
};

// The default noise models at 10 Hz; 320x240 unless told.
Outcome RunScenario(const World& world, const std::filesystem::path& folder, SlamOptions options = {},
                    ImageSize size = {}, Camera camera = {}) {
  SimulatorOptions simulator;
  simulator.width = size.width;
  simulator.height = size.height;
  simulator.rate_hz = 10.0;
  simulator.camera_height_m = camera.height_m;
  simulator.camera_pitch_deg = camera.pitch_deg;
  simulator.camera_roll_deg = camera.roll_deg;
  if (!std::filesystem::exists(folder)) Simulate(world, folder, simulator);
  Sequence sequence = Sequence::Open(folder, {});
  if (camera.calibrate) {
    const Eigen::Isometry3d truth = sequence.sensor().camera_in_base;
    sequence.SetMounting(LevelForwardCamera(0.1, 1.0), "a placeholder");
    const FloorCalibration found = ApplyFloorCalibration(&sequence);
    EXPECT_NEAR(found.height_m, camera.height_m, 0.02);
    EXPECT_NEAR(found.pitch_deg, camera.pitch_deg, 0.5);
    EXPECT_NEAR(found.roll_deg, camera.roll_deg, 0.5);
    EXPECT_LT((sequence.sensor().camera_in_base.translation() - truth.translation()).norm(), 0.02);
  }
  return testing::MapSequence(sequence, world, options);
}

class SlamAccuracy : public ::testing::TestWithParam<Scenario> {};

void ExpectAccuracyTargets(const Outcome& o, const std::string& name) {
  // Trajectory: at most half the odometry's error and at most 0.25 m.
  EXPECT_LE(o.ate, 0.5 * o.odometry_ate) << name;
  EXPECT_LE(o.ate, 0.25) << name;
  // Rooms: one per true room, plus or minus one; no two overlapping by more than 10 %.
  EXPECT_NEAR(o.map.mapped_rooms, o.map.true_rooms, 1) << name;
  EXPECT_LE(o.map.worst_overlap, 0.10) << name;
  // Objects: median error under 0.25 m, no instance mapped twice in one room.
  EXPECT_GE(o.map.mapped_objects, 3) << name;
  EXPECT_LT(o.map.median_object_error_m, 0.25) << name;
  EXPECT_EQ(o.map.duplicate_objects, 0) << name;
  // The current room's graph stays a room's size: when the robot changes rooms the count
  // becomes the new room's, far below the whole map's.
  int total_nodes = 0, changes = 0, fell = 0, largest = 0;
  for (std::size_t i = 1; i < o.run.frames.size(); ++i) {
    largest = std::max(largest, o.run.frames[i].nodes);
    if (o.run.frames[i].room == o.run.frames[i - 1].room) continue;
    ++changes;
    fell += o.run.frames[i].nodes < o.run.frames[i - 1].nodes;
  }
  for (const auto& f : o.run.frames) total_nodes = std::max(total_nodes, f.frame);
  EXPECT_GE(changes, 2) << name;
  EXPECT_GE(fell, changes / 2) << name;  // entering a smaller room than the one left
  const int keyframes_and_landmarks = static_cast<int>(o.run.map.rooms.size() + o.run.map.objects.size());
  EXPECT_LT(largest, 0.8 * (keyframes_and_landmarks + total_nodes / 3)) << name;
}

// The same world (and the same odometry: the same seed) at the default camera's 640x480 and at
// 320x240: each meets the targets, and the method does not depend on the image size.
TEST_P(SlamAccuracy, MeetsTheAccuracyTargetsAtBothImageSizes) {
  testing::TempDir dir;
  const Scenario& s = GetParam();
  const Outcome small = RunScenario(s.world, dir / "small", {}, {320, 240});
  const Outcome full = RunScenario(s.world, dir / "full", {}, {640, 480});
  RecordProperty("ate_320x240_m", std::to_string(small.ate));
  RecordProperty("ate_640x480_m", std::to_string(full.ate));
  RecordProperty("odometry_ate_m", std::to_string(small.odometry_ate));
  ExpectAccuracyTargets(small, s.name + " at 320x240");
  ExpectAccuracyTargets(full, s.name + " at 640x480");
  EXPECT_DOUBLE_EQ(small.odometry_ate, full.odometry_ate) << "the same odometry at both sizes";
  // The finer image must not map worse: at most 1.5 times the 320x240 ATE (below 1 cm the
  // difference is noise). Issue 16's defect was 0.08 m at 640x480 against 0.02 m at 320x240.
  // Mapping better with four times the pixels is allowed: on the demo world (seed 1), 0.0129 m
  // at 640x480 against 0.0137 m at 320x240.
  EXPECT_LE(full.ate, 1.5 * std::max(small.ate, 0.01))
      << s.name << ": ATE " << small.ate << " m at 320x240, " << full.ate << " m at 640x480";
  // A bundled world's 320x240 run is the default profile's seed 1 of profile_accuracy_test,
  // which leaves it to this test: held here to that test's bounds.
  if (testing::IsFirstBundledWorld(s.name)) {
    testing::ExpectWithinBounds(small, testing::BoundsFor("default"), s.name + " at 320x240, seed 1");
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, SlamAccuracy, ::testing::ValuesIn(Scenarios()),
                         [](const auto& test) { return test.param.name; });

// The TUM pioneer's camera, 0.6 m up and 6 degrees down (rolled 2 degrees too, as a mounting
// may be), behind a placeholder mounting: the floor gives it back, and the maps meet the
// targets. The level camera's figures from the same odometry are SlamAccuracy's at 320x240.
TEST(SlamAccuracyPioneerCamera, CalibratedFromTheFloorItMeetsTheTargets) {
  testing::TempDir dir;
  for (const char* name : {"demo", "suite"}) {
    const std::string asset = std::string("worlds/") + name + ".json";
    const World world = ParseWorld(std::string(BundledAsset(asset)), asset);
    const Outcome pioneer = RunScenario(world, dir / (std::string(name) + "_pioneer"), {}, {}, {0.6, 6.0, 2.0, true});
    RecordProperty(std::string(name) + "_ate_pioneer_camera_m", std::to_string(pioneer.ate));
    RecordProperty(std::string(name) + "_odometry_ate_m", std::to_string(pioneer.odometry_ate));
    ExpectAccuracyTargets(pioneer, std::string(name) + " with the pioneer's camera");
  }
}

TEST(SlamDeterminism, TheSynchronousModeGivesTheSameOutputsEveryRun) {
  testing::TempDir dir;
  GeneratedWorldOptions world;
  world.rooms = 2;
  const World w = GenerateCorridorWorld(world);
  const Outcome a = RunScenario(w, dir / "seq"), b = RunScenario(w, dir / "seq");
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(FormatTumLine(a.trajectory[i]), FormatTumLine(b.trajectory[i])) << i;
  }
  for (std::size_t i = 0; i < a.run.frames.size(); ++i) {
    ASSERT_EQ(a.run.frames[i].room, b.run.frames[i].room);
    ASSERT_EQ(a.run.frames[i].nodes, b.run.frames[i].nodes);
  }
}

TEST(SlamBackground, TheWorkerThreadModeMapsAsWell) {
  testing::TempDir dir;
  GeneratedWorldOptions world;
  world.rooms = 3;
  world.seed = 3;
  SlamOptions options;
  options.backend.background = true;
  const Outcome o = RunScenario(GenerateCorridorWorld(world), dir / "seq", options);
  EXPECT_LE(o.ate, 0.5 * o.odometry_ate);
  EXPECT_LE(o.ate, 0.25);
  EXPECT_NEAR(o.map.mapped_rooms, o.map.true_rooms, 1);
}

}  // namespace
}  // namespace roomslam

namespace roomslam {
namespace {

TEST(SlamGlobalGraph, TheBaselineOptimisesEverythingWhileRoomsKeepOneVisit) {
  testing::TempDir dir;
  GeneratedWorldOptions world;
  world.rooms = 3;
  world.seed = 9;
  const World w = GenerateCorridorWorld(world);
  SlamOptions global;
  global.backend.graph = GraphMode::kGlobal;
  const Outcome per_room = RunScenario(w, dir / "seq");
  const Outcome one = RunScenario(w, dir / "seq", global);
  int per_room_largest = 0, global_largest = 0;
  for (const auto& f : per_room.run.frames) per_room_largest = std::max(per_room_largest, f.nodes);
  for (const auto& f : one.run.frames) global_largest = std::max(global_largest, f.nodes);
  // The global graph ends holding every graph pose and landmark; a room's, one visit's worth.
  EXPECT_GT(global_largest, 2 * per_room_largest);
  EXPECT_EQ(one.run.frames.back().nodes, global_largest);
  EXPECT_LE(one.ate, 0.25);
  EXPECT_EQ(one.run.map.method, "RoomSLAM front-end, one global graph");
}

}  // namespace
}  // namespace roomslam
