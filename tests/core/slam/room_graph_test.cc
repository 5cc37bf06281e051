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

// A room seen on a first visit (keyframes 0 to 2 facing the walls x = 3 and y = 2), left for 4 m
// of a square and entered again (keyframes 8 to 10) with odometry that says the robot is back
// where it began; the second visit's measurements of the old walls are taken `offset` metres
// nearer to the wall x = 3 than odometry allows.
SlamMap LoopMap(double offset, GraphSelection* selection) {
  SlamMap map;
  const int east = map.AddWall({3.0, 0.0}, true), north = map.AddWall({2.0, M_PI / 2}, true);
  const std::vector<Pose2> truth{{0, 0, 0},    {0.2, 0, 0},  {0.4, 0, 0},  {1.0, 0, 0},
                                 {1.0, -1, 0}, {0.0, -1, 0}, {-0.6, -1, 0}, {-0.6, 0, 0},
                                 {0.0, 0, 0},  {0.2, 0, 0},  {0.4, 0, 0}};
  for (std::size_t k = 0; k < truth.size(); ++k) {
    Keyframe kf;
    kf.id = static_cast<int>(k);
    kf.odometry = kf.pose = truth[k];
    kf.entry = k == 0 || k == 8;
    kf.entry_prior = truth[k];
    if (k <= 2 || k >= 8) {
      const Pose2 seen_from = k >= 8 ? Pose2(truth[k].x() + offset, truth[k].y(), 0.0) : truth[k];
      for (const int w : {east, north}) {
        const WallLine seen = WallInRobotFrame(map.walls[w].line, seen_from);
        kf.walls.push_back({w, seen.Canonical(), seen.rho >= 0 ? 1 : -1});
        map.walls[w].observers.push_back(kf.id);
      }
    }
    map.keyframes.push_back(kf);
    selection->keyframes.push_back(kf.id);
  }
  selection->walls = {east, north};
  selection->fixed_keyframes = {0};
  return map;
}

TEST(RoomGraph, ALoopThatFitsIsKeptAndOneThatDoesNotIsPutBack) {
  const GraphOptions options = SlamOptions{}.graph();
  GraphSelection selection;
  SlamMap map = LoopMap(0.0, &selection);
  LoopCheck check = CheckLoop(&map, selection, 8, options, 0.999);
  EXPECT_TRUE(check.kept);
  EXPECT_EQ(check.dof, 2 * 2 * 3);  // three keyframes measuring two old walls
  EXPECT_NEAR(check.bound, ChiSquareQuantile(0.999, 12), 1e-9);
  EXPECT_LT(check.chi2, 1.0);
  EXPECT_NEAR(map.keyframes[10].pose.x(), 0.4, 1e-3);

  // 0.5 m off where 5 m of odometry put the robot: the loop's measurements cannot be explained.
  map = LoopMap(0.5, &(selection = {}));
  const Pose2 before = map.keyframes[10].pose;
  check = CheckLoop(&map, selection, 8, options, 0.999);
  EXPECT_FALSE(check.kept);
  EXPECT_GT(check.chi2, check.bound);
  EXPECT_EQ(map.keyframes[10].pose.translation(), before.translation());  // put back as it was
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
