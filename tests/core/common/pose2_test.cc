#include "core/common/pose2.h"

#include <gtest/gtest.h>

#include <numbers>

namespace roomslam {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(0.0), 0.0, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);  // -pi is not in (-pi, pi]
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-5 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(1e3), std::remainder(1e3, 2 * kPi), 1e-9);
}

TEST(Pose2, ComposesLikeHomogeneousMatrices) {
  const Pose2 a(1.0, 2.0, 0.4), b(-0.5, 0.3, -1.2);
  const Eigen::Matrix3d product = a.matrix() * b.matrix();
  EXPECT_TRUE((a * b).matrix().isApprox(product, 1e-12));
  EXPECT_TRUE((a * a.inverse()).matrix().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(Pose2, TransformsPointsFromRobotToWorld) {
  const Pose2 robot(2.0, 1.0, kPi / 2);
  const Eigen::Vector2d world = robot * Eigen::Vector2d(1.0, 0.0);  // one metre ahead
  EXPECT_NEAR(world.x(), 2.0, 1e-12);
  EXPECT_NEAR(world.y(), 2.0, 1e-12);
}

TEST(ApplyOdometry, Eq3RecoversTheTrueMotionInAnyOdometryFrame) {
  // The odometry frame is arbitrary: eq. (3) only uses the relative motion z_{i-1}^-1 z_i.
  const Pose2 offset(10.0, -4.0, 2.0);
  const Pose2 truth0(0, 0, 0), truth1(0.3, 0.1, 0.2), truth2(0.5, 0.4, 0.7);
  Pose2 estimate = truth0;
  estimate = ApplyOdometry(estimate, offset * truth0, offset * truth1);
  EXPECT_TRUE(estimate.matrix().isApprox(truth1.matrix(), 1e-12));
  estimate = ApplyOdometry(estimate, offset * truth1, offset * truth2);
  EXPECT_TRUE(estimate.matrix().isApprox(truth2.matrix(), 1e-12));
}

TEST(Interpolate, TakesTheShortestArc) {
  const Pose2 a(0, 0, kPi - 0.1), b(2, 0, -kPi + 0.1);
  const Pose2 mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(mid.theta()), kPi, 1e-12);
}

}  // namespace
}  // namespace roomslam
