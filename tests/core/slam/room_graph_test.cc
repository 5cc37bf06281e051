#include "core/slam/room_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "core/common/random.h"
#include "tests/core/slam/measure_wall.h"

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
      MeasureWall(&map, &kf, w, truth);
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
  EXPECT_EQ(summary.edges, 1 + 39 + 80 + 2);  // prior, odometry, wall observations, square walls
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  const Pose2& last = map.keyframes.back().pose;
  // Dead reckoning ends 0.3 m off the corridor's centre line and 0.08 rad askew.
  EXPECT_GT(std::fabs(map.keyframes.back().odometry.y()), 0.29);
  EXPECT_NEAR(last.y(), 0.0, 0.03);
  EXPECT_NEAR(last.theta(), 0.0, 0.02);
  EXPECT_NEAR(map.walls[north].line.rho, 1.0, 0.02);
  const GraphSummary measured = MeasureGraph(map, selection, options.graph());
  EXPECT_EQ(measured.nodes, summary.nodes);
  EXPECT_EQ(measured.edges, summary.edges);
}

// Driving 3.8 m at a wall x = 5, beside a wall y = 1, on odometry that says 3 % more than the
// robot went: with odometry_scale_sigma, the graph finds the scale from how near the wall came,
// and the last pose where the walls put it; the odometry taken as it is, the walls have to
// fight each of its steps.
TEST(RoomGraph, OneScaleOnTheOdometryIsEstimatedFromTheWallsItDroveTowards) {
  SlamMap map;
  const int east = map.AddWall({5.0, 0.0}, true), north = map.AddWall({1.0, M_PI / 2}, true);
  for (int k = 0; k < 20; ++k) {
    const Pose2 truth(0.2 * k, 0.0, 0.0);
    Keyframe kf;
    kf.id = k;
    kf.raw_odometry = kf.odometry = kf.pose = Pose2(1.03 * truth.x(), 0.0, 0.0);
    kf.entry = k == 0;
    for (const int w : {east, north}) {
      MeasureWall(&map, &kf, w, truth);
    }
    map.keyframes.push_back(kf);
  }
  SlamOptions options;
  options.walls.sigma_rho_m = 0.02;
  options.walls.sigma_theta_deg = 0.5;
  GraphSelection selection;
  for (const Keyframe& kf : map.keyframes) selection.keyframes.push_back(kf.id);
  selection.walls = {east, north};
  selection.fixed_keyframes = {0};
  SlamMap unscaled = map;
  const GraphSummary plain = OptimiseGraph(&unscaled, selection, options.graph());
  EXPECT_EQ(plain.odometry_scale, 1.0);
  selection.odometry_scale_sigma = 0.05;
  const GraphSummary scaled = OptimiseGraph(&map, selection, options.graph());
  EXPECT_NEAR(scaled.odometry_scale, 1.0 / 1.03, 0.005);
  EXPECT_NEAR(map.keyframes.back().pose.x(), 3.8, 0.02);
  EXPECT_NEAR(map.walls[east].line.rho, 5.0, 0.02);
  // As it is, the odometry (0.114 m long at the end) keeps part of its error.
  EXPECT_GT(std::fabs(unscaled.keyframes.back().pose.x() - 3.8), 2.0 * std::fabs(map.keyframes.back().pose.x() - 3.8));
}

// Nine rooms in a 3 x 3 grid share eight walls (x and y = 0, 4, 8, 12), one graph pose in each
// room's middle measuring its four sides: the whole map's graph holds each room's walls square to
// a direction of the room's own, nine directions for eight walls (the parameter blocks had been
// reserved by wall, and a generated floor of 5 rooms ran out of them).
TEST(RoomGraph, TheWholeMapsGraphHoldsEveryRoomSquareWhereRoomsOutnumberWalls) {
  SlamMap map;
  std::array<int, 4> along_x{}, along_y{};  // the lines x = 4 i and y = 4 j
  for (int i = 0; i < 4; ++i) {
    along_x[i] = map.AddWall({4.0 * i, 0.0}, true);
    along_y[i] = map.AddWall({4.0 * i, M_PI / 2}, true);
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const int room = map.AddRoom({along_y[j], along_x[i + 1], along_y[j + 1], along_x[i]});
      const Pose2 truth(4.0 * i + 2.0, 4.0 * j + 2.0, 0.0);
      Keyframe kf;
      kf.id = static_cast<int>(map.keyframes.size());
      kf.room = room;
      kf.raw_odometry = kf.odometry = kf.pose = truth;
      kf.entry = true;
      kf.entry_prior = truth;
      for (const int w : map.rooms[room].walls) {
        MeasureWall(&map, &kf, w, truth);
        map.walls[w].ExtendSeen(truth.translation() + Eigen::Vector2d(-1.0, -1.0),
                                truth.translation() + Eigen::Vector2d(1.0, 1.0));
      }
      map.rooms[room].keyframes.push_back(kf.id);
      map.keyframes.push_back(kf);
    }
  }
  GraphSelection selection;
  for (const Keyframe& kf : map.keyframes) selection.keyframes.push_back(kf.id);
  for (const Wall& wall : map.walls) selection.walls.push_back(wall.id);
  selection.fixed_keyframes = {0};
  selection.odometry_scale_sigma = 0.05;
  const SlamOptions options;
  ASSERT_GT(options.backend.square_sigma_deg, 0.0);
  const GraphSummary summary = OptimiseGraph(&map, selection, options.graph());
  // Prior on the scale, 8 steps, 36 wall measurements, 4 square walls in each of the 9 rooms.
  EXPECT_EQ(summary.edges, 1 + 8 + 36 + 36);
  EXPECT_NEAR(summary.odometry_scale, 1.0, 1e-6);
  EXPECT_NEAR(map.keyframes.back().pose.x(), 10.0, 1e-6);
}

// A robot facing the wall x = 4 turns a quarter turn in place, its odometry turning 4 degrees
// too far (within what the back-end assumes of a turn), and then sees only the wall y = 3. The
// wall seen after the turn starts with the turn's heading error; held square to the wall before
// it, it and the poses that saw it are turned most of the way back.
double HeadingErrorAfterATurnDeg(double square_sigma_deg, double square_gate_deg, SlamMap* map_out = nullptr) {
  SlamMap map;
  const int east = map.AddWall({4.0, 0.0}, true);
  const int north = map.AddWall({3.0, M_PI / 2}, true);
  const int room = map.AddRoom({east, north, map.AddWall({2.0, M_PI}, false), map.AddWall({2.0, -M_PI / 2}, false)});
  constexpr double kTurn = M_PI / 2, kError = 4.0 * M_PI / 180.0;
  Pose2 odometry;
  for (int k = 0; k < 16; ++k) {
    const double done = std::clamp((k - 4) / 6.0, 0.0, 1.0);  // turning from keyframe 4 to 10
    const Pose2 truth(0.0, 0.0, kTurn * done);
    odometry = Pose2(0.0, 0.0, (kTurn + kError) * done);
    Keyframe kf;
    kf.id = k;
    kf.room = room;
    kf.odometry = kf.pose = odometry;
    kf.entry = k == 0;
    const int seen = k < 5 ? east : k >= 10 ? north : -1;
    if (seen >= 0) {
      const WallLine line = WallInRobotFrame(map.walls[seen].line, truth);
      kf.walls.push_back({seen, line.Canonical(), line.rho >= 0 ? 1 : -1});
      map.walls[seen].observers.push_back(k);
    }
    map.keyframes.push_back(kf);
    map.rooms[room].keyframes.push_back(k);
  }
  // The north wall as its first measurement put it, from the dead-reckoned pose.
  map.walls[north].line = {3.0, M_PI / 2 + kError};
  GraphSelection selection{map.rooms[room].keyframes, {east, north}, {}, {}, true};
  SlamOptions options;
  options.backend.square_sigma_deg = square_sigma_deg;
  options.backend.square_gate_deg = square_gate_deg;
  options.backend.max_iterations = 50;
  OptimiseGraph(&map, selection, options.graph());
  const double error = (map.keyframes.back().pose.theta() - kTurn) * 180.0 / M_PI;
  if (map_out) *map_out = std::move(map);
  return error;
}

TEST(RoomGraph, AWallFirstSeenAfterATurnIsHeldSquareToTheWallBeforeIt) {
  const double off = HeadingErrorAfterATurnDeg(0.0, 6.0);
  SlamMap map;
  const double held = HeadingErrorAfterATurnDeg(1.0, 6.0, &map);
  const double outside_gate = HeadingErrorAfterATurnDeg(1.0, 3.0);
  EXPECT_GT(std::fabs(off), 3.5);  // nothing corrects the turn
  // Most of the way back: the robust loss holds a wall 4 degrees off square less than quadratically.
  EXPECT_LT(std::fabs(held), 2.0);
  EXPECT_NEAR(map.walls[1].line.theta, M_PI / 2, 1.5 * M_PI / 180.0);
  // The turn's error was inside the gate; with a gate narrower than it, the walls are not held.
  EXPECT_GT(std::fabs(outside_gate), 3.5);
}

// Walls of a room are held square only when within the gate of the direction most of their
// seen length takes: a diagonal wall is left out, and so is a room with one wall of each kind.
TEST(FindSquareWalls, TheDirectionMostOfTheSeenLengthTakesAndTheWallsWithinTheGate) {
  SlamMap map;
  const auto wall = [&](double theta_deg, double length) {
    const double theta = theta_deg * M_PI / 180.0;
    const int id = map.AddWall({1.0, theta}, true);
    const Eigen::Vector2d foot(std::cos(theta), std::sin(theta)), along(-std::sin(theta), std::cos(theta));
    map.walls[id].ExtendSeen(foot, foot + length * along);
    return id;
  };
  const int a = wall(10.0, 4.0), b = wall(101.0, 3.0), c = wall(-170.5, 4.0);  // square, within a degree
  const int diagonal = wall(55.0, 5.0), face = wall(14.0, 0.5);                  // 45 degrees off; 4 off
  const double gate = 6.0 * M_PI / 180.0;
  const std::optional<SquareWalls> square = FindSquareWalls(map, {a, diagonal, b, face, c}, gate);
  ASSERT_TRUE(square);
  EXPECT_EQ(square->walls, (std::vector<int>{a, b, face, c}));
  // The seen-length weighted mean, modulo a quarter turn: (4*10 + 3*11 + 4*9.5 + 0.5*14) / 11.5.
  EXPECT_NEAR(square->direction * 180.0 / M_PI, (40.0 + 33.0 + 38.0 + 7.0) / 11.5, 0.1);
  // The diagonal wall's direction has more seen length than any single one of the others, not
  // more than them together; a gate of 3 degrees leaves the face out.
  EXPECT_EQ(FindSquareWalls(map, {a, diagonal, b, face, c}, 3.0 * M_PI / 180.0)->walls, (std::vector<int>{a, b, c}));
  EXPECT_FALSE(FindSquareWalls(map, {a, diagonal}, gate));  // one wall of each direction
  EXPECT_FALSE(FindSquareWalls(map, {a}, gate));
  EXPECT_FALSE(FindSquareWalls(map, {}, gate));
}

// A wall 0.2 m thick at x = 2 (faces x = 1.9 and x = 2.1), driven through by a doorway along
// y = 0 beside a wall y = 1, on exact odometry: each side measures its own face. Taken as one
// line, the graph pulls the poses of one side towards the other by part of the thickness;
// with the thickness a parameter it finds the 0.2 m and leaves every pose where it was.
TEST(RoomGraph, AWallMeasuredFromBothSidesIsTwoFacesItsThicknessApart) {
  for (const double sigma : {0.0, 0.3}) {
    SCOPED_TRACE(sigma);
    SlamMap map;
    const int wall = map.AddWall({1.9, 0.0}, true), north = map.AddWall({1.0, M_PI / 2}, true);
    for (int k = 0; k < 20; ++k) {
      const Pose2 truth(0.2 * k, 0.0, 0.0);
      Keyframe kf;
      kf.id = k;
      kf.odometry = kf.pose = truth;
      kf.entry = k == 0;
      MeasureWall(&map, &kf, north, truth);
      if (std::fabs(truth.x() - 2.0) > 0.3) {  // the face on the robot's side
        const WallLine face{truth.x() < 2.0 ? 1.9 : 2.1, 0.0};
        const WallLine seen = WallInRobotFrame(face, truth);
        kf.walls.push_back({wall, seen.Canonical(), seen.rho >= 0 ? 1 : -1});
        map.walls[wall].observers.push_back(k);
      }
      map.keyframes.push_back(kf);
    }
    std::vector<int> keyframes(20);
    for (int k = 0; k < 20; ++k) keyframes[k] = k;
    SlamOptions options;
    options.walls.sigma_rho_m = 0.02;
    options.backend.wall_thickness_sigma_m = sigma;
    OptimiseGraph(&map, {keyframes, {wall, north}, {}, {}}, options.graph());
    double worst = 0.0;
    for (const Keyframe& kf : map.keyframes) worst = std::max(worst, std::fabs(kf.pose.x() - 0.2 * kf.id));
    if (sigma > 0.0) {
      EXPECT_NEAR(map.walls[wall].thickness_m, 0.2, 0.01);
      EXPECT_EQ(map.walls[wall].thickness_face, 1);  // first measured from x < 1.9
      EXPECT_LT(worst, 0.01);
    } else {
      EXPECT_EQ(map.walls[wall].thickness_face, 0);
      EXPECT_GT(worst, 0.05);
    }
  }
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
