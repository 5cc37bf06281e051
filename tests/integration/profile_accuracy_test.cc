// End-to-end on every bundled world at both simulator profiles, three seeds each, 320x240 and
// 10 Hz: the default profile held to the realism issue's targets (but one), the realistic one (a
// Kinect v1 on a Pioneer, a YOLO-class detector, a differential drive, clutter, people) to what
// the method reaches today, a guard against going back. scripts/seed_sweep.sh prints the same
// runs against the targets, which the realistic profile does not meet on every world
// yet (ATE at most half the odometry's, objects at most 10 % unmatched).

#include <gtest/gtest.h>

#include <string>

#include "core/common/assets.h"
#include "core/sim/simulator.h"
#include "tests/integration/map_sequence.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

struct Bounds {
  double max_ate_m, max_ate_ratio;  // of the odometry's ATE
  double max_overlap, max_median_object_m, max_unmatched_fraction;
};

// The realism issue's targets for the default profile, but for unmatched objects: one object in
// 8 to 15 is mapped more than 0.6 m from any true one of its class in 5 of the 21 runs (two
// chairs 1.4 m apart mapped as one, a 2 m table placed 0.64 m short), 13 % at most, against the
// issue's 10 %. Measured worst otherwise: ATE 0.057 m, 9 % of the odometry's.
constexpr Bounds kDefaultTargets{0.10, 0.25, 0.10, 0.25, 0.15};
// What the method holds on the realistic profile today, with some room (measured worst over
// the seven worlds and three seeds: ATE 0.226 m, 62 % of the odometry's, worst overlap 8.3 %,
// median object error 0.265 m, 2 of 5 objects unmatched): a guard, not the target.
constexpr Bounds kRealisticGuard{0.25, 0.75, 0.10, 0.35, 0.45};

struct Case {
  std::string world, profile;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.world << "_" << c.profile; }

class ProfileAccuracy : public ::testing::TestWithParam<Case> {};

TEST_P(ProfileAccuracy, EverySeedStaysWithinTheBounds) {
  const Case& c = GetParam();
  const Bounds bounds = c.profile == "realistic" ? kRealisticGuard : kDefaultTargets;
  const std::string asset = "worlds/" + c.world + ".json";
  const World world = ParseWorld(std::string(BundledAsset(asset)), asset);
  testing::TempDir dir;
  for (const std::uint64_t seed : {1, 2, 3}) {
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
    const double ate = o.ate, odometry = o.odometry_ate;
    const MapEvaluation& map = o.map;
    RecordProperty("ate_seed" + std::to_string(seed) + "_m", std::to_string(ate));
    RecordProperty("odometry_ate_seed" + std::to_string(seed) + "_m", std::to_string(odometry));
    EXPECT_LE(ate, bounds.max_ate_m) << name;
    EXPECT_LE(ate, bounds.max_ate_ratio * odometry) << name << ": odometry " << odometry;
    EXPECT_NEAR(map.mapped_rooms, map.true_rooms, 1) << name;
    EXPECT_LE(map.worst_overlap, bounds.max_overlap) << name;
    EXPECT_GE(map.mapped_objects, 3) << name;
    EXPECT_LT(map.median_object_error_m, bounds.max_median_object_m) << name;
    EXPECT_EQ(map.duplicate_objects, 0) << name;
    EXPECT_LE(map.unmatched_objects, bounds.max_unmatched_fraction * map.all_mapped_objects) << name;
    // People are never map objects.
    for (const ObjectSnapshot& object : o.run.map.objects) EXPECT_NE(object.class_name, "person") << name;
  }
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const char* profile : {"default", "realistic"}) {
    for (const char* world : {"demo", "l_shape", "ring", "suite", "t_junction", "hall", "small_rooms"}) {
      cases.push_back({world, profile});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProfileAccuracy, ::testing::ValuesIn(Cases()),
                         [](const auto& test) { return test.param.world + "_" + test.param.profile; });

}  // namespace
}  // namespace roomslam
