#pragma once

// The bounds the end-to-end accuracy tests hold a mapped sequence to, by simulator profile (the
// realism issue's targets), and which of their runs each test makes: the default profile's
// seed-1 run of the first seven bundled worlds at 320x240 is slam_accuracy_test's (which maps it
// at 640x480 too), held there to these bounds as well, so profile_accuracy_test runs seeds 2 and
// 3 of those.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/integration/map_sequence.h"

namespace roomslam::testing {

struct Bounds {
  double max_ate_m, max_ate_ratio;  // of the odometry's ATE
  double max_overlap, max_median_object_m, max_unmatched_fraction;
  double min_coverage;              // of each true room the robot enters, by mapped rooms
  int max_duplicates;
};

// The realism issue's targets for the default profile, on every bundled world. Measured worst
// over the eleven worlds and three seeds at 320x240: ATE 0.027 m, 8 % of the odometry's; rooms
// overlapping by 3.6 %, every entered room at least 99 % covered; median object error 0.115 m;
// no object mapped twice, none more than 0.6 m from a true object of its class (one of 8 on
// `l_shape` seed 1 before a table's footprint was placed where neither far corner is seen).
constexpr Bounds kDefaultTargets{0.10, 0.25, 0.10, 0.25, 0.10, 0.8, 0};
// The realism issue's targets for the realistic profile, on every bundled world. Measured worst:
// ATE 0.12 m (`corridor40` seed 3), 24 % of the odometry's (`open_plan` seed 2); rooms
// overlapping by 4.0 %, every entered room at least 95 % covered; median object error 0.174 m
// (`l_shape` seed 3; 0.37 m on `corridor40` seed 2 before the whole map's graph at the end);
// no object mapped twice; 1 of 10 objects more than 0.6 m from a true one of its class on two
// runs (`ring` seed 2, `home` seed 3), 10 %.
constexpr Bounds kRealisticTargets{0.25, 0.50, 0.10, 0.25, 0.10, 0.8, 0};

// The first seven bundled worlds, whose default seed-1 run slam_accuracy_test makes.
inline const std::vector<std::string>& FirstBundledWorlds() {
  static const std::vector<std::string> worlds{"demo", "l_shape", "ring", "suite", "t_junction", "hall", "small_rooms"};
  return worlds;
}

inline bool IsFirstBundledWorld(const std::string& world) {
  for (const std::string& w : FirstBundledWorlds()) {
    if (w == world) return true;
  }
  return false;
}

inline const Bounds& BoundsFor(const std::string& profile) {
  return profile == "realistic" ? kRealisticTargets : kDefaultTargets;
}

// The seeds profile_accuracy_test maps (320x240, 10 Hz): 1 to 3, but seed 1 of the default
// profile on the first seven bundled worlds, which is slam_accuracy_test's run.
inline std::vector<std::uint64_t> ProfileTestSeeds(const std::string& world, const std::string& profile) {
  if (profile == "default" && IsFirstBundledWorld(world)) return {2, 3};
  return {1, 2, 3};
}

inline void ExpectWithinBounds(const Outcome& o, const Bounds& bounds, const std::string& name) {
  const MapEvaluation& map = o.map;
  EXPECT_LE(o.ate, bounds.max_ate_m) << name;
  EXPECT_LE(o.ate, bounds.max_ate_ratio * o.odometry_ate) << name << ": odometry " << o.odometry_ate;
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
}

}  // namespace roomslam::testing
