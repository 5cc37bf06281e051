#include "core/slam/room_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"

namespace roomslam {
namespace {

// A robot driving along a corridor between walls y = 1 and y = -1, seeing both, with biased
// odometry: optimising the room's graph must pull the drifting poses back onto the walls.
TEST(RoomGraph, WallsCorrectDriftingOdometry) {
  SlamMap map;
  const int north = map.AddWall({1.0, M_PI / 2}, true);
  const int south = map.AddWall({1.0, -M_PI / 2}, true);
  const int room = map.AddRoom({north, map.AddWall({10.0, 0.0}, false), south, map.AddWall({1.0, M_PI}, false)});
  Random random(4);
  Pose2 odometry;
  Pose2 truth;
  for (int k = 0; k < 40; ++k) {
    truth = Pose2(0.2 * k, 0.0, 0.0);
    // Within the odometry noise assumed by the back-end, but always the same way: a bias.
    if (k > 0) odometry = odometry * Pose2(0.2, 0.0, 0.002);
    Keyframe kf;
    kf.id = k;
    kf.room = room;
    kf.odometry = odometry;
    kf.pose = odometry;  // the initial guess is dead reckoning
    kf.entry = k == 0;
    kf.entry_prior = Pose2();
    for (const int w : {north, south}) {
      const WallLine seen = WallInRobotFrame(map.walls[w].line, truth);
      kf.walls.push_back({w, seen.Canonical(), seen.rho >= 0 ? 1 : -1});
      map.walls[w].observers.push_back(k);
    }
    map.keyframes.push_back(kf);
    map.rooms[room].keyframes.push_back(k);
  }
  // Start the walls a little off, too.
  map.walls[north].line.rho = 1.1;
  GraphSelection selection{map.rooms[room].keyframes, {north, south}, {}, {}};
  SlamOptions options;  // walls measured as precisely as a long wall's fit allows
  options.walls.sigma_rho_m = 0.02;
  options.walls.sigma_theta_deg = 0.5;
  const GraphSummary summary = OptimiseGraph(&map, selection, options.graph());
  EXPECT_EQ(summary.nodes, 42);
  EXPECT_EQ(summary.edges, 1 + 39 + 80);  // prior, odometry, wall observations
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  const Pose2& last = map.keyframes.back().pose;
  // Dead reckoning ends 0.3 m off the corridor's centre line and 0.08 rad askew.
  EXPECT_GT(std::fabs(map.keyframes.back().odometry.y()), 0.29);
  EXPECT_NEAR(last.y(), 0.0, 0.03);
  EXPECT_NEAR(last.theta(), 0.0, 0.02);
  EXPECT_NEAR(map.walls[north].line.rho, 1.0, 0.02);
  const GraphSummary measured = MeasureGraph(map, selection);
  EXPECT_EQ(measured.nodes, summary.nodes);
  EXPECT_EQ(measured.edges, summary.edges);
}

TEST(RoomGraph, OdometrySigmaFollowsTheMotionModel) {
  MotionOptions options;
  const Eigen::Vector3d still = OdometrySigma(Pose2(), options);
  EXPECT_DOUBLE_EQ(still.x(), options.min_translation_sigma_m);
  const Eigen::Vector3d metre = OdometrySigma(Pose2(1.0, 0.0, 0.5), options);
  EXPECT_DOUBLE_EQ(metre.x(), options.translation_sigma_per_m);
  EXPECT_DOUBLE_EQ(metre.z(), options.rotation_sigma_per_rad * 0.5 + options.rotation_sigma_per_m);
}

}  // namespace
}  // namespace roomslam
