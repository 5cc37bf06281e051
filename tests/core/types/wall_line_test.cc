#include "core/types/wall_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/random.h"

namespace roomslam {
namespace {

constexpr double kPi = std::numbers::pi;

// The wall through two world points, from first principles.
WallLine Through(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = (q - p).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  return WallLine{n.dot(p), std::atan2(n.y(), n.x())}.Canonical();
}

TEST(WallLine, Eq2MatchesTransformingPointsIntoTheRobotFrame) {
  Random random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d p(random.Uniform(-5, 5), random.Uniform(-5, 5));
    const Eigen::Vector2d q(random.Uniform(-5, 5), random.Uniform(-5, 5));
    if ((p - q).norm() < 0.5) continue;
    const Pose2 robot(random.Uniform(-3, 3), random.Uniform(-3, 3), random.Uniform(-kPi, kPi));
    const WallLine world = Through(p, q);
    // Eq. (2) against the line through the two points expressed in the robot frame.
    const WallLine predicted = WallInRobotFrame(world, robot).Canonical();
    const WallLine expected = Through(robot.inverse() * p, robot.inverse() * q);
    EXPECT_NEAR(predicted.rho, expected.rho, 1e-9);
    EXPECT_NEAR(AngleDistance(predicted.theta, expected.theta), 0.0, 1e-9);
    // And back: the inverse of eq. (2).
    const WallLine back = WallInWorldFrame(WallInRobotFrame(world, robot), robot);
    EXPECT_NEAR(back.rho, world.rho, 1e-9);
    EXPECT_NEAR(AngleDistance(back.theta, world.theta), 0.0, 1e-9);
  }
}

TEST(WallLine, Eq2GivesNegativeRhoWhenTheRobotIsBeyondTheWall) {
  const WallLine wall{2.0, 0.0};  // x = 2
  const WallLine seen = WallInRobotFrame(wall, Pose2(3.0, 0.0, 0.0));
  EXPECT_NEAR(seen.rho, -1.0, 1e-12);
  const WallLine canonical = seen.Canonical();
  EXPECT_NEAR(canonical.rho, 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(canonical.theta), kPi, 1e-12);  // the wall is behind the robot
}

TEST(WallLine, CanonicalFormIsUniqueAndPreservesTheLine) {
  const WallLine a{-1.5, 0.3};
  const WallLine c = a.Canonical();
  EXPECT_GE(c.rho, 0.0);
  const Eigen::Vector2d on_line = a.rho * a.normal();
  EXPECT_NEAR(c.SignedDistance(on_line), 0.0, 1e-12);
}

TEST(WallLine, DirectionRunsAlongTheLineAQuarterTurnLeftOfTheNormal) {
  const WallLine line{2.0, 0.7};
  const Eigen::Vector2d n = line.normal(), d = line.direction();
  EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  EXPECT_NEAR(n.x() * d.y() - n.y() * d.x(), 1.0, 1e-12);  // normal x direction: left turn
  EXPECT_NEAR(line.SignedDistance(line.rho * n + 3.0 * d), 0.0, 1e-12);
}

TEST(WallLine, FitsLinesToNoisyPoints) {
  Random random(2);
  Eigen::Matrix2Xd points(2, 200);
  for (int i = 0; i < 200; ++i) points.col(i) = Eigen::Vector2d(3.0 + random.Gaussian(0.01), random.Uniform(-2, 2));
  const auto fit = FitLine(points);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->rho, 3.0, 0.01);
  EXPECT_NEAR(AngleDistance(fit->theta, 0.0), 0.0, 0.01);
  EXPECT_FALSE(FitLine(Eigen::Matrix2Xd(2, 1)));
}

TEST(WallLine, IntersectionsAndCrossings) {
  const auto corner = Intersect({2.0, 0.0}, {3.0, kPi / 2});
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->x(), 2.0, 1e-12);
  EXPECT_NEAR(corner->y(), 3.0, 1e-12);
  EXPECT_FALSE(Intersect({2.0, 0.0}, {3.0, 0.0}));
  EXPECT_TRUE(SegmentCrosses({2.0, 0.0}, {1.9, 0}, {2.1, 0}));
  EXPECT_FALSE(SegmentCrosses({2.0, 0.0}, {1.0, 0}, {1.9, 5}));
}

}  // namespace
}  // namespace roomslam
