// End-to-end on every bundled world at both simulator profiles, three seeds each, 320x240 and
// 10 Hz: the default profile held to the realism issue's targets (but one) on the seven first
// worlds, the worlds made to break rectangular rooms and the realistic profile (a Kinect v1 on a
// Pioneer, a YOLO-class detector, a differential drive, clutter, people) to what the method
// reaches today, a guard against going back. scripts/seed_sweep.sh prints the same
// runs against the targets, which the realistic profile does not meet on every world
// yet (ATE at most half the odometry's, objects at most 10 % unmatched). Seed 1 of the default
// profile on the seven first worlds is slam_accuracy_test's run, held to the same bounds there
// (accuracy_bounds.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/common/assets.h"
#include "core/sim/simulator.h"
#include "tests/integration/accuracy_bounds.h"
#include "tests/integration/map_sequence.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

using testing::Bounds;

struct Case {
  std::string world, profile;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.world << "_" << c.profile; }

class ProfileAccuracy : public ::testing::TestWithParam<Case> {};

// The mapped room that covers most of the named true room, or -1.
int MappedRoomOf(const testing::Outcome& o, const World& world, const std::string& name) {
  const auto room = std::find_if(world.rooms.begin(), world.rooms.end(), [&](const WorldRoom& r) { return r.name == name; });
  if (room == world.rooms.end()) return -1;
  int best = -1;
  double best_share = 0.0;
  for (const RoomSnapshot& mapped : o.run.map.rooms) {
    std::vector<Eigen::Vector2d> polygon;
    for (const Eigen::Vector2d& p : mapped.polygon) polygon.push_back((o.map_to_world * p.homogeneous()).head<2>());
    const double share = CoveredShare(room->polygon, {polygon});
    if (share > best_share) best_share = share, best = mapped.id;
  }
  return best;
}

TEST_P(ProfileAccuracy, EverySeedStaysWithinTheBounds) {
  const Case& c = GetParam();
  const Bounds& bounds = testing::BoundsFor(c.world, c.profile);
  const std::string asset = "worlds/" + c.world + ".json";
  const World world = ParseWorld(std::string(BundledAsset(asset)), asset);
  testing::TempDir dir;
  for (const std::uint64_t seed : testing::ProfileTestSeeds(c.world, c.profile)) {
    const std::string name = c.world + " at " + c.profile + ", seed " + std::to_string(seed);
    SimulatorOptions simulator;
    simulator.UseProfile(*NamedProfile(c.profile));
    simulator.width = 320;
    simulator.height = 240;
    simulator.rate_hz = 10.0;
    simulator.seed = seed;
    const auto folder = dir / ("seed" + std::to_string(seed));
    Simulate(world, folder, simulator);
    // Scored against the sequence's own world: the profile's clutter is in it, marked so.
    const testing::Outcome o = testing::MapSequence(Sequence::Open(folder, {}), LoadWorld(folder / "world.json"));
    RecordProperty("ate_seed" + std::to_string(seed) + "_m", std::to_string(o.ate));
    RecordProperty("odometry_ate_seed" + std::to_string(seed) + "_m", std::to_string(o.odometry_ate));
    testing::ExpectWithinBounds(o, bounds, name);
    if (c.world == "corridor40") {
      // Its two end rooms are alike, furniture and all, 36 m apart: two rooms of the map.
      EXPECT_NE(MappedRoomOf(o, world, "west room"), MappedRoomOf(o, world, "east room")) << name;
    }
  }
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const char* profile : {"default", "realistic"}) {
    for (const char* world : {"demo", "l_shape", "ring", "suite", "t_junction", "hall", "small_rooms", "home",
                              "open_plan", "corridor40"}) {
      cases.push_back({world, profile});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProfileAccuracy, ::testing::ValuesIn(Cases()),
                         [](const auto& test) { return test.param.world + "_" + test.param.profile; });

}  // namespace
}  // namespace roomslam
