#include "core/slam/room_graph.h"  // GraphFit, CheckLoop: core/slam/graph_fit.cc

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tests/core/slam/measure_wall.h"

namespace roomslam {
namespace {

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
        MeasureWall(&map, &kf, w, seen_from);
      }
    }
    map.keyframes.push_back(kf);
    selection->keyframes.push_back(kf.id);
  }
  selection->walls = {east, north};
  selection->fixed_keyframes = {0};
  return map;
}

TEST(GraphFit, ALoopThatFitsIsKeptAndOneThatDoesNotIsPutBack) {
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

// A wall 0.2 m thick at x = 2 measured exactly from both sides, every pose where it was: the
// whole map's chi2 explains each side's face by the wall's thickness, and with none it counts
// the thickness against every measurement from the far side.
TEST(GraphFit, TheWholeGraphsChi2MeasuresTheFarSideFromTheOtherFace) {
  SlamMap map;
  const int wall = map.AddWall({1.9, 0.0}, true);
  for (int k = 0; k < 10; ++k) {
    const Pose2 truth(k < 5 ? 0.2 * k : 2.6 + 0.2 * k, 0.0, 0.0);
    Keyframe kf;
    kf.id = k;
    kf.odometry = kf.pose = truth;
    const WallLine seen = WallInRobotFrame({k < 5 ? 1.9 : 2.1, 0.0}, truth);
    kf.walls.push_back({wall, seen.Canonical(), seen.rho >= 0 ? 1 : -1});
    map.walls[wall].observers.push_back(k);
    map.keyframes.push_back(kf);
  }
  const GraphOptions options = SlamOptions{}.graph();
  const GraphFit one_line = EvaluateWholeGraph(map, options);
  map.walls[wall].thickness_m = 0.2;
  map.walls[wall].thickness_face = 1;
  const GraphFit two_faces = EvaluateWholeGraph(map, options);
  EXPECT_NEAR(two_faces.chi2, 0.0, 1e-9);
  EXPECT_NEAR(one_line.chi2, 5 * std::pow(0.2 / options.wall_sigma_rho_m, 2), 1e-6);
  EXPECT_EQ(two_faces.parameters, one_line.parameters + 1);
}

}  // namespace
}  // namespace roomslam
