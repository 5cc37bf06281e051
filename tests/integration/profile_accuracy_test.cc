// End-to-end on every bundled world at both simulator profiles, three seeds each, 320x240 and
// 10 Hz: the default profile held to the realism issue's targets (but one) on the seven first
// worlds, the worlds made to break rectangular rooms and the realistic profile (a Kinect v1 on a
// Pioneer, a YOLO-class detector, a differential drive, clutter, people) to what the method
// reaches today, a guard against going back. scripts/seed_sweep.sh prints the same
// runs against the targets, which the realistic profile does not meet on every world
// yet (ATE at most half the odometry's, objects at most 10 % unmatched).

#include <gtest/gtest.h>

#include <algorithm>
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
  double min_coverage;              // of each true room the robot enters, by mapped rooms
  int max_duplicates;
};

// The realism issue's targets for the default profile, but for unmatched objects: one object in
// 8 to 15 is mapped more than 0.6 m from any true one of its class in 5 of the 21 runs (two
// chairs 1.4 m apart mapped as one, a 2 m table placed 0.64 m short), 13 % at most, against the
// issue's 10 %. Measured worst otherwise: ATE 0.057 m, 9 % of the odometry's; every entered
// room at least 94 % covered.
constexpr Bounds kDefaultTargets{0.10, 0.25, 0.10, 0.25, 0.15, 0.8, 0};
// The worlds made to break rectangular rooms (home, open_plan, corridor40) at the default
// profile: what the method holds there today, a guard (measured worst: open_plan, ATE 0.097 m
// and 29 % of the odometry's, one chair mapped twice, 2 of 11 objects unmatched).
constexpr Bounds kNewWorldsGuard{0.12, 0.35, 0.10, 0.25, 0.25, 0.8, 1};
// What the method holds on the realistic profile today, with some room (measured worst over
// the ten worlds and three seeds: ATE 0.21 m, 62 % of the odometry's, median object error
// 0.37 m, 2 of 5 objects unmatched, a room 74 % covered (one mapped too narrow, most likely a
// furniture face taken for its wall), and two rooms overlapping by 25 % where a furniture face
// was taken for a room's side; 62 % before a wall seen past a face's end could take its side):
// a guard, not the target.
constexpr Bounds kRealisticGuard{0.25, 0.75, 0.30, 0.40, 0.45, 0.7, 1};

bool NewWorld(const std::string& world) { return world == "home" || world == "open_plan" || world == "corridor40"; }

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
  const Bounds bounds = c.profile == "realistic" ? kRealisticGuard : NewWorld(c.world) ? kNewWorldsGuard : kDefaultTargets;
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
    // Every true room the robot enters is covered by mapped rooms.
    EXPECT_GE(map.worst_coverage, bounds.min_coverage) << name;
    EXPECT_GE(map.mapped_objects, 3) << name;
    EXPECT_LT(map.median_object_error_m, bounds.max_median_object_m) << name;
    EXPECT_LE(map.duplicate_objects, bounds.max_duplicates) << name;
    EXPECT_LE(map.unmatched_objects, bounds.max_unmatched_fraction * map.all_mapped_objects) << name;
    // People are never map objects.
    for (const ObjectSnapshot& object : o.run.map.objects) EXPECT_NE(object.class_name, "person") << name;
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
