// End-to-end on every bundled world at both simulator profiles, three seeds each, 320x240 and
// 10 Hz, held to the realism issue's targets (accuracy_bounds.h): the default profile, and the
// realistic one (a Kinect v1 on a Pioneer, a YOLO-class detector, a differential drive, clutter,
// people). scripts/seed_sweep.sh prints the same runs against the same targets. Seed 1 of the
// default profile on the seven first worlds is slam_accuracy_test's run, held to the same
// bounds there.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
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
  const Bounds& bounds = testing::BoundsFor(c.profile);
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

// Rewrites a sequence's odometry.txt: each reading's position replaced by `move(t, position,
// yaw)`, the rest as it was.
template <typename Move>
void RewriteOdometry(const std::filesystem::path& odometry, Move move) {
  std::ifstream in(odometry);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out << line << "\n";
      continue;
    }
    std::istringstream fields(line);
    double t, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    const Eigen::Vector2d p = move(t, Eigen::Vector2d(x, y), 2.0 * std::atan2(qz, qw));
    out << std::fixed << std::setprecision(6) << t << " " << p.x() << " " << p.y() << " " << z << " "
        << std::setprecision(9) << qx << " " << qy << " " << qz << " " << qw << "\n";
  }
  in.close();
  std::ofstream(odometry) << out.str();
}

// The 40 m corridor at the default profile, seed 1, 320x240 and 10 Hz, into `folder`.
World SimulateCorridor(const std::filesystem::path& folder) {
  const std::string asset = "worlds/corridor40.json";
  const World world = ParseWorld(std::string(BundledAsset(asset)), asset);
  SimulatorOptions simulator;
  simulator.width = 320;
  simulator.height = 240;
  simulator.rate_hz = 10.0;
  simulator.seed = 1;
  Simulate(world, folder, simulator);
  return world;
}

// A wheel radius 3 % too large stretches every distance the odometry reports by 3 %: on the 40 m
// corridor, the rooms the robot leaves measure it, and the odometry calibrated online keeps the
// trajectory nearer the truth than the readings as they are (0.27 against 0.36 m when written);
// the whole map's graph at the end, which estimates one scale on the readings from every room
// at once, takes it to 0.009 m.
TEST(OdometryCalibration, AWheelRadiusErrorIsCorrectedFromTheRoomsLeftAndByTheWholeMap) {
  testing::TempDir dir;
  const World world = SimulateCorridor(dir / "seq");
  std::optional<Eigen::Vector2d> first;
  RewriteOdometry(dir / "seq" / "odometry.txt", [&](double, const Eigen::Vector2d& p, double) {
    if (!first) first = p;
    return Eigen::Vector2d(*first + 1.03 * (p - *first));
  });
  const Sequence sequence = Sequence::Open(dir / "seq", {});
  SlamOptions online;
  online.backend.final_global = false;
  SlamOptions as_read = online;
  as_read.motion.calibrate_scale = false;
  const double uncalibrated = testing::MapSequence(sequence, world, as_read).ate;
  const double calibrated = testing::MapSequence(sequence, world, online).ate;
  const double whole_map = testing::MapSequence(sequence, world).ate;
  RecordProperty("uncalibrated_ate_m", std::to_string(uncalibrated));
  RecordProperty("calibrated_ate_m", std::to_string(calibrated));
  RecordProperty("whole_map_ate_m", std::to_string(whole_map));
  EXPECT_LT(calibrated, 0.85 * uncalibrated);
  EXPECT_LT(whole_map, 0.25 * calibrated);
  EXPECT_LT(whole_map, 0.05);
}

// Wheels that slip 0.3 m forward on the way out, halfway along the corridor, where the camera
// sees nothing across the corridor's axis: the rooms mapped after it sit 0.3 m off until the
// way back meets the bench and the plant mapped before it. The whole map's graph at the end
// carries the rooms between back with the robot (ATE 0.153 to 0.071 m, median object error
// 0.168 to 0.059 m, when written).
TEST(WholeMapGraph, ASlipWhereNoWallSawItIsTakenOutOfTheRoomsMappedAfterIt) {
  testing::TempDir dir;
  const World world = SimulateCorridor(dir / "seq");
  // The slip: from where the robot passes x = 20.5 m on the way out to x = 22 m.
  double slip_from = -1.0, slip_to = -1.0;
  {
    const Sequence truth = Sequence::Open(dir / "seq", {});
    for (const SequenceFrame& f : truth.frames()) {
      const double x = f.groundtruth_base->x();
      if (slip_from < 0.0 && x > 20.5) slip_from = f.timestamp;
      if (slip_to < 0.0 && x > 22.0) slip_to = f.timestamp;
    }
  }
  ASSERT_GT(slip_to, slip_from);
  std::optional<double> heading;
  RewriteOdometry(dir / "seq" / "odometry.txt", [&](double t, const Eigen::Vector2d& p, double yaw) {
    if (t < slip_from) return p;
    if (!heading) heading = yaw;
    const double share = std::min(1.0, (t - slip_from) / (slip_to - slip_from));
    return Eigen::Vector2d(p + share * 0.3 * Eigen::Vector2d(std::cos(*heading), std::sin(*heading)));
  });
  const Sequence sequence = Sequence::Open(dir / "seq", {});
  SlamOptions per_room;
  per_room.backend.final_global = false;
  const testing::Outcome rooms_only = testing::MapSequence(sequence, world, per_room);
  const testing::Outcome whole_map = testing::MapSequence(sequence, world);
  RecordProperty("per_room_ate_m", std::to_string(rooms_only.ate));
  RecordProperty("whole_map_ate_m", std::to_string(whole_map.ate));
  EXPECT_LT(whole_map.ate, 0.6 * rooms_only.ate);
  EXPECT_LT(whole_map.map.median_object_error_m, 0.6 * rooms_only.map.median_object_error_m);
  EXPECT_LT(whole_map.ate, 0.1);
  EXPECT_EQ(whole_map.map.mapped_rooms, whole_map.map.true_rooms);
  EXPECT_EQ(whole_map.map.duplicate_objects, 0);
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const char* profile : {"default", "realistic"}) {
    for (const char* world : {"demo", "l_shape", "ring", "suite", "t_junction", "hall", "small_rooms", "home",
                              "open_plan", "corridor40", "studio"}) {
      cases.push_back({world, profile});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ProfileAccuracy, ::testing::ValuesIn(Cases()),
                         [](const auto& test) { return test.param.world + "_" + test.param.profile; });

}  // namespace
}  // namespace roomslam
