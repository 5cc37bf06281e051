// End-to-end on one real floor (the IPA benchmark's Freiburg52_scan, tests/fixtures/ipa): CI's
// guard on the room scores of the development set, which scripts/dev_set.py runs in full.

#include <gtest/gtest.h>

#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/integration/map_sequence.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

TEST(RealFloor, RoomsScoreAsTheBenchmarkAsks) {
  const World world = LoadWorld(std::filesystem::path(ROOMSLAM_SOURCE_DIR) / "tests/fixtures/ipa/Freiburg52_scan.json");
  testing::TempDir dir;
  SimulatorOptions simulator;
  simulator.width = 160;
  simulator.height = 120;
  simulator.rate_hz = 10.0;
  simulator.seed = 1;
  Simulate(world, dir.path() / "seq", simulator);
  // The sequence's copy of the world says which objects the camera saw.
  const World seen = LoadWorld(dir.path() / "seq" / "world.json");
  const testing::Outcome o = testing::MapSequence(Sequence::Open(dir.path() / "seq", {}), seen);
  ASSERT_TRUE(o.map.room_recall && o.map.room_precision);
  EXPECT_GE(*o.map.room_recall, 0.85);
  EXPECT_GE(*o.map.room_precision, 0.85);
  EXPECT_LE(o.map.worst_overlap, 0.10);
  EXPECT_EQ(o.map.entered_rooms, 10);
  EXPECT_GE(o.map.worst_coverage, 0.80);
  EXPECT_LE(o.ate, 0.25 * o.odometry_ate);
  EXPECT_EQ(o.map.duplicate_objects, 0);
  ASSERT_TRUE(o.map.true_objects_detected);
  EXPECT_GT(*o.map.true_objects_detected, 0);
  EXPECT_GE(o.map.detected_objects_found, 0.6 * *o.map.true_objects_detected);
}

}  // namespace
}  // namespace roomslam
